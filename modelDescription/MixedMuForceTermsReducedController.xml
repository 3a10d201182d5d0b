<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MixedMuForceTermsReducedController" guid="{e2a7c04b-6f19-4d3e-8b52-0c9d4f6a1e87}" description="Smallest balanced truncation of the force-terms mixed mu controller of the robust study that keeps robust performance (am2, am3 -&gt; u), exact over each communication step" version="1.0" generationTool="avcosim" variableNamingConvention="flat" numberOfEventIndicators="0">
    <CoSimulation modelIdentifier="MixedMuForceTermsReducedController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
        <ScalarVariable name="y1" valueReference="0" description="measurement 1 (controller input)" causality="input" variability="continuous">
            <Real start="0"/>
        </ScalarVariable>
        <ScalarVariable name="y2" valueReference="1" description="measurement 2 (controller input)" causality="input" variability="continuous">
            <Real start="0"/>
        </ScalarVariable>
        <ScalarVariable name="y3" valueReference="2" description="measurement 3 (controller input)" causality="input" variability="continuous">
            <Real start="0"/>
        </ScalarVariable>
        <ScalarVariable name="y4" valueReference="3" description="measurement 4 (controller input)" causality="input" variability="continuous">
            <Real start="0"/>
        </ScalarVariable>
        <ScalarVariable name="u1" valueReference="4" description="control 1: C x + D y, 0 before enableTime" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="u2" valueReference="5" description="control 2: C x + D y, 0 before enableTime" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="controllerFile" valueReference="6" description="state-space JSON: relative to resources/, an absolute path or a file: URI" causality="parameter" variability="fixed">
            <String start="reduced_force_terms.json"/>
        </ScalarVariable>
        <ScalarVariable name="enableTime" valueReference="7" description="before it the outputs are 0 and the controller state rests at 0" causality="parameter" variability="fixed">
            <Real unit="s" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="nStates" valueReference="8" description="order of the controller" causality="calculatedParameter" variability="fixed">
            <Integer/>
        </ScalarVariable>
    </ModelVariables>
    <ModelStructure>
        <Outputs>
            <Unknown index="5" dependencies="1 2 3 4"/>
            <Unknown index="6" dependencies="1 2 3 4"/>
        </Outputs>
        <InitialUnknowns>
            <Unknown index="5"/>
            <Unknown index="6"/>
            <Unknown index="9"/>
        </InitialUnknowns>
    </ModelStructure>
</fmiModelDescription>
