<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ConformanceProbe" instantiationToken="{5b0d6c1e-8f3a-4d27-9a61-c0ffee000001}" description="Test unit of the avcosim FMI export layer" version="1.0" generationTool="avcosim" variableNamingConvention="flat">
    <CoSimulation modelIdentifier="ConformanceProbe" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
    <UnitDefinitions>
        <Unit name="m">
            <BaseUnit m="1"/>
        </Unit>
        <Unit name="m/s">
            <BaseUnit m="1" s="-1"/>
        </Unit>
    </UnitDefinitions>
    <LogCategories>
        <Category name="logEvents"/>
        <Category name="logStatusWarning"/>
        <Category name="logStatusDiscard"/>
        <Category name="logStatusError"/>
        <Category name="logStatusFatal"/>
        <Category name="logAll"/>
        <Category name="logProbe"/>
    </LogCategories>
    <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
    <ModelVariables>
        <Float64 name="u" valueReference="0" description="input rate" causality="input" variability="continuous" unit="m/s" start="0"/>
        <Float64 name="y" valueReference="1" description="gain*u + x (direct feedthrough)" causality="output" variability="continuous" unit="m"/>
        <Float64 name="x" valueReference="2" description="integral of rate*u" causality="output" variability="continuous" unit="m"/>
        <Float64 name="averageInput" valueReference="3" description="mean of u over the steps taken (hidden sum)" causality="output" variability="continuous"/>
        <Int32 name="steps" valueReference="4" description="steps taken since initialization, plus stepOffset" causality="output" variability="discrete"/>
        <String name="greeting" valueReference="5" description="first line of the greeting resource" causality="output" variability="discrete"/>
        <Float64 name="gain" valueReference="6" description="feedthrough gain" causality="parameter" variability="fixed" start="2"/>
        <Float64 name="rate" valueReference="7" description="integration rate" causality="parameter" variability="tunable" start="1"/>
        <Int32 name="stepOffset" valueReference="8" description="initial step count" causality="parameter" variability="fixed" start="3"/>
        <Boolean name="enabled" valueReference="9" description="false: y is 0" causality="parameter" variability="fixed" start="true"/>
        <Boolean name="discardSteps" valueReference="10" description="true: every step is discarded" causality="parameter" variability="tunable" start="false"/>
        <String name="greetingFile" valueReference="11" description="resource file to read" causality="parameter" variability="fixed">
            <Start value="greeting.txt"/>
        </String>
        <Float64 name="gainSquared" valueReference="12" description="gain^2" causality="calculatedParameter" variability="fixed"/>
        <Float64 name="time" valueReference="13" description="simulation time (the independent variable)" causality="independent" variability="continuous"/>
    </ModelVariables>
    <ModelStructure>
        <Output valueReference="1" dependencies="0"/>
        <Output valueReference="2" dependencies=""/>
        <Output valueReference="3" dependencies=""/>
        <Output valueReference="4" dependencies=""/>
        <Output valueReference="5" dependencies=""/>
        <InitialUnknown valueReference="1"/>
        <InitialUnknown valueReference="2"/>
        <InitialUnknown valueReference="3"/>
        <InitialUnknown valueReference="4"/>
        <InitialUnknown valueReference="5"/>
        <InitialUnknown valueReference="12"/>
    </ModelStructure>
</fmiModelDescription>
