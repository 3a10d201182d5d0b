<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NlmsIdentifier" guid="{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20401}" description="NLMS identification of an FIR path under white-noise excitation, at 1600 Hz" version="1.0" generationTool="avcosim" variableNamingConvention="flat" numberOfEventIndicators="0">
    <CoSimulation modelIdentifier="NlmsIdentifier" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    </LogCategories>
    <DefaultExperiment startTime="0" stopTime="18.75" stepSize="0.000625"/>
    <ModelVariables>
        <ScalarVariable name="response" valueReference="0" description="measured response of the path to the excitation" causality="input" variability="continuous">
            <Real start="0"/>
        </ScalarVariable>
        <ScalarVariable name="excitation" valueReference="1" description="white-noise excitation played into the path" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="error" valueReference="2" description="a priori estimation error: response minus the estimate&apos;s prediction" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="misalignment" valueReference="3" description="misalignment of the estimate against trueResponseFile, dB (0 when no true response is given)" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="length" valueReference="4" description="number of FIR taps estimated" causality="parameter" variability="fixed">
            <Integer start="800"/>
        </ScalarVariable>
        <ScalarVariable name="stepSize" valueReference="5" description="NLMS step size mu, 0 &lt; mu &lt; 2" causality="parameter" variability="fixed">
            <Real start="0.6"/>
        </ScalarVariable>
        <ScalarVariable name="regularisation" valueReference="6" description="eps of the step mu / (eps + ||x||^2)" causality="parameter" variability="fixed">
            <Real start="1e-06"/>
        </ScalarVariable>
        <ScalarVariable name="excitationStd" valueReference="7" description="standard deviation of the excitation" causality="parameter" variability="fixed">
            <Real start="1"/>
        </ScalarVariable>
        <ScalarVariable name="seed" valueReference="8" description="seed of the excitation" causality="parameter" variability="fixed">
            <Integer start="1"/>
        </ScalarVariable>
        <ScalarVariable name="estimateFile" valueReference="9" description="FIR file the estimate is written to when the run terminates (.json or text; relative to the working directory; empty, the default: not written; never inside the FMU&apos;s resources/)" causality="parameter" variability="fixed">
            <String start=""/>
        </ScalarVariable>
        <ScalarVariable name="trueResponseFile" valueReference="10" description="FIR file of the true response, for the misalignment output (relative to resources/; empty: none)" causality="parameter" variability="fixed">
            <String start=""/>
        </ScalarVariable>
    </ModelVariables>
    <ModelStructure>
        <Outputs>
            <Unknown index="2" dependencies=""/>
            <Unknown index="3" dependencies=""/>
            <Unknown index="4" dependencies=""/>
        </Outputs>
        <InitialUnknowns>
            <Unknown index="2"/>
            <Unknown index="3"/>
            <Unknown index="4"/>
        </InitialUnknowns>
    </ModelStructure>
</fmiModelDescription>
