<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="NlmsIdentifier" instantiationToken="{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20401}" description="NLMS identification of an FIR path under white-noise excitation, at 1600 Hz" version="1.0" generationTool="avcosim" variableNamingConvention="flat">
    <CoSimulation modelIdentifier="NlmsIdentifier" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
        <Float64 name="response" valueReference="0" description="measured response of the path to the excitation" causality="input" variability="continuous" start="0"/>
        <Float64 name="excitation" valueReference="1" description="white-noise excitation played into the path" causality="output" variability="continuous"/>
        <Float64 name="error" valueReference="2" description="a priori estimation error: response minus the estimate&apos;s prediction" causality="output" variability="continuous"/>
        <Float64 name="misalignment" valueReference="3" description="misalignment of the estimate against trueResponseFile, dB (0 when no true response is given)" causality="output" variability="continuous"/>
        <Int32 name="length" valueReference="4" description="number of FIR taps estimated" causality="parameter" variability="fixed" start="800"/>
        <Float64 name="stepSize" valueReference="5" description="NLMS step size mu, 0 &lt; mu &lt; 2" causality="parameter" variability="fixed" start="0.6"/>
        <Float64 name="regularisation" valueReference="6" description="eps of the step mu / (eps + ||x||^2)" causality="parameter" variability="fixed" start="1e-06"/>
        <Float64 name="excitationStd" valueReference="7" description="standard deviation of the excitation" causality="parameter" variability="fixed" start="1"/>
        <Int32 name="seed" valueReference="8" description="seed of the excitation" causality="parameter" variability="fixed" start="1"/>
        <String name="estimateFile" valueReference="9" description="FIR file the estimate is written to when the run terminates (.json or text; relative to the working directory; empty, the default: not written; never inside the FMU&apos;s resources/)" causality="parameter" variability="fixed">
            <Start value=""/>
        </String>
        <String name="trueResponseFile" valueReference="10" description="FIR file of the true response, for the misalignment output (relative to resources/; empty: none)" causality="parameter" variability="fixed">
            <Start value=""/>
        </String>
        <Float64 name="time" valueReference="11" description="simulation time (the independent variable)" causality="independent" variability="continuous"/>
    </ModelVariables>
    <ModelStructure>
        <Output valueReference="1" dependencies=""/>
        <Output valueReference="2" dependencies=""/>
        <Output valueReference="3" dependencies=""/>
        <InitialUnknown valueReference="1"/>
        <InitialUnknown valueReference="2"/>
        <InitialUnknown valueReference="3"/>
    </ModelStructure>
</fmiModelDescription>
