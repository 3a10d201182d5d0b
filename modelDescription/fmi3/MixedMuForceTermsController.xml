<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="MixedMuForceTermsController" instantiationToken="{9c3e5a71-2d48-4b96-a0f3-7e1b6d8c2f54}" description="Mixed mu controller of the robust study by DK iteration weighted towards mixed mu, on accelerations with their force terms, as the plant unit measures them (am2, am3 -&gt; u), exact over each communication step" version="1.0" generationTool="avcosim" variableNamingConvention="flat">
    <CoSimulation modelIdentifier="MixedMuForceTermsController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
    <UnitDefinitions>
        <Unit name="s">
            <BaseUnit s="1"/>
        </Unit>
    </UnitDefinitions>
    <LogCategories>
        <Category name="logEvents"/>
        <Category name="logStatusWarning"/>
        <Category name="logStatusDiscard"/>
        <Category name="logStatusError"/>
        <Category name="logStatusFatal"/>
        <Category name="logAll"/>
        <Category name="logController"/>
    </LogCategories>
    <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
    <ModelVariables>
        <Float64 name="y1" valueReference="0" description="measurement 1 (controller input)" causality="input" variability="continuous" start="0"/>
        <Float64 name="y2" valueReference="1" description="measurement 2 (controller input)" causality="input" variability="continuous" start="0"/>
        <Float64 name="y3" valueReference="2" description="measurement 3 (controller input)" causality="input" variability="continuous" start="0"/>
        <Float64 name="y4" valueReference="3" description="measurement 4 (controller input)" causality="input" variability="continuous" start="0"/>
        <Float64 name="u1" valueReference="4" description="control 1: C x + D y, 0 before enableTime" causality="output" variability="continuous"/>
        <Float64 name="u2" valueReference="5" description="control 2: C x + D y, 0 before enableTime" causality="output" variability="continuous"/>
        <String name="controllerFile" valueReference="6" description="state-space JSON: relative to resources/, an absolute path or a file: URI" causality="parameter" variability="fixed">
            <Start value="mu_mixed_force_terms.json"/>
        </String>
        <Float64 name="enableTime" valueReference="7" description="before it the outputs are 0 and the controller state rests at 0" causality="parameter" variability="fixed" unit="s" start="0"/>
        <Int32 name="nStates" valueReference="8" description="order of the controller" causality="calculatedParameter" variability="fixed"/>
        <Float64 name="time" valueReference="9" description="simulation time (the independent variable)" causality="independent" variability="continuous"/>
    </ModelVariables>
    <ModelStructure>
        <Output valueReference="4" dependencies="0 1 2 3"/>
        <Output valueReference="5" dependencies="0 1 2 3"/>
        <InitialUnknown valueReference="4"/>
        <InitialUnknown valueReference="5"/>
        <InitialUnknown valueReference="8"/>
    </ModelStructure>
</fmiModelDescription>
