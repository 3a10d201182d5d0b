<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="DisturbanceSource" instantiationToken="{75118cf1-209f-44ab-86fa-b68cc377959a}" description="Disturbance force: coloured noise (white noise through gain/(s + pole), exact per step), white noise, multisine, step or impulse; seeded and reproducible" version="1.0" generationTool="avcosim" variableNamingConvention="flat">
    <CoSimulation modelIdentifier="DisturbanceSource" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
    <UnitDefinitions>
        <Unit name="N">
            <BaseUnit kg="1" m="1" s="-2"/>
        </Unit>
        <Unit name="s">
            <BaseUnit s="1"/>
        </Unit>
        <Unit name="1/s">
            <BaseUnit s="-1"/>
        </Unit>
        <Unit name="N2.s">
            <BaseUnit kg="2" m="2" s="-3"/>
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
    <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
    <ModelVariables>
        <Float64 name="d" valueReference="0" description="disturbance force" causality="output" variability="continuous" unit="N"/>
        <String name="kind" valueReference="1" description="coloured_noise, white_noise, multisine, step or impulse" causality="parameter" variability="fixed" initial="exact">
            <Start value="coloured_noise"/>
        </String>
        <Float64 name="noiseStd" valueReference="2" description="standard deviation of the white noise (held over each step)" causality="parameter" variability="fixed" initial="exact" unit="N" start="1"/>
        <Int32 name="seed" valueReference="3" description="seed of the noise and of random multisine phases" causality="parameter" variability="fixed" initial="exact" start="1"/>
        <Float64 name="filterGain" valueReference="4" description="coloured noise: gain of the colouring filter gain/(s + pole)" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.25"/>
        <Float64 name="filterPole" valueReference="5" description="coloured noise: pole of the colouring filter, &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.25"/>
        <String name="amplitudes" valueReference="6" description="multisine: amplitudes in N, comma-separated" causality="parameter" variability="fixed" initial="exact">
            <Start value=""/>
        </String>
        <String name="frequencies" valueReference="7" description="multisine: frequencies in Hz, comma-separated" causality="parameter" variability="fixed" initial="exact">
            <Start value=""/>
        </String>
        <String name="phases" valueReference="8" description="multisine: phases in rad, comma-separated (empty: all 0)" causality="parameter" variability="fixed" initial="exact">
            <Start value=""/>
        </String>
        <Boolean name="randomPhases" valueReference="9" description="multisine: phases drawn uniformly in [0, 2 pi) from seed" causality="parameter" variability="fixed" initial="exact" start="false"/>
        <Float64 name="stepAmplitude" valueReference="10" description="step: final value; impulse: height of the single sample" causality="parameter" variability="fixed" initial="exact" unit="N" start="1"/>
        <Float64 name="stepTime" valueReference="11" description="step: when it rises; impulse: the first communication point at or after it carries the sample" causality="parameter" variability="fixed" initial="exact" unit="s" start="0"/>
        <Float64 name="noiseIntensity" valueReference="12" description="coloured noise: two-sided PSD of a continuous white noise, used instead of noiseStd when &gt; 0 (sample std sqrt(noiseIntensity / h): the spectrum of d then does not depend on the step)" causality="parameter" variability="fixed" initial="exact" unit="N2.s" start="0"/>
        <Float64 name="time" valueReference="13" description="simulation time (the independent variable)" causality="independent" variability="continuous"/>
    </ModelVariables>
    <ModelStructure>
        <Output valueReference="0" dependencies=""/>
        <InitialUnknown valueReference="0"/>
    </ModelStructure>
</fmiModelDescription>
