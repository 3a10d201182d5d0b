<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ConformanceProbe" guid="{5b0d6c1e-8f3a-4d27-9a61-c0ffee000001}" description="Test unit of the avcosim FMI export layer" version="1.0" generationTool="avcosim" variableNamingConvention="flat" numberOfEventIndicators="0">
    <CoSimulation modelIdentifier="ConformanceProbe" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
        <ScalarVariable name="u" valueReference="0" description="input rate" causality="input" variability="continuous">
            <Real unit="m/s" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="y" valueReference="1" description="gain*u + x (direct feedthrough)" causality="output" variability="continuous">
            <Real unit="m"/>
        </ScalarVariable>
        <ScalarVariable name="x" valueReference="2" description="integral of rate*u" causality="output" variability="continuous">
            <Real unit="m"/>
        </ScalarVariable>
        <ScalarVariable name="averageInput" valueReference="3" description="mean of u over the steps taken (hidden sum)" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="steps" valueReference="4" description="steps taken since initialization, plus stepOffset" causality="output" variability="discrete">
            <Integer/>
        </ScalarVariable>
        <ScalarVariable name="greeting" valueReference="5" description="first line of the greeting resource" causality="output" variability="discrete">
            <String/>
        </ScalarVariable>
        <ScalarVariable name="gain" valueReference="6" description="feedthrough gain" causality="parameter" variability="fixed">
            <Real start="2"/>
        </ScalarVariable>
        <ScalarVariable name="rate" valueReference="7" description="integration rate" causality="parameter" variability="tunable">
            <Real start="1"/>
        </ScalarVariable>
        <ScalarVariable name="stepOffset" valueReference="8" description="initial step count" causality="parameter" variability="fixed">
            <Integer start="3"/>
        </ScalarVariable>
        <ScalarVariable name="enabled" valueReference="9" description="false: y is 0" causality="parameter" variability="fixed">
            <Boolean start="true"/>
        </ScalarVariable>
        <ScalarVariable name="discardSteps" valueReference="10" description="true: every step is discarded" causality="parameter" variability="tunable">
            <Boolean start="false"/>
        </ScalarVariable>
        <ScalarVariable name="greetingFile" valueReference="11" description="resource file to read" causality="parameter" variability="fixed">
            <String start="greeting.txt"/>
        </ScalarVariable>
        <ScalarVariable name="gainSquared" valueReference="12" description="gain^2" causality="calculatedParameter" variability="fixed">
            <Real/>
        </ScalarVariable>
    </ModelVariables>
    <ModelStructure>
        <Outputs>
            <Unknown index="2" dependencies="1"/>
            <Unknown index="3" dependencies=""/>
            <Unknown index="4" dependencies=""/>
            <Unknown index="5" dependencies=""/>
            <Unknown index="6" dependencies=""/>
        </Outputs>
        <InitialUnknowns>
            <Unknown index="2"/>
            <Unknown index="3"/>
            <Unknown index="4"/>
            <Unknown index="5"/>
            <Unknown index="6"/>
            <Unknown index="13"/>
        </InitialUnknowns>
    </ModelStructure>
</fmiModelDescription>
