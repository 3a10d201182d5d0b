<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FxlmsController" instantiationToken="{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20402}" description="Feedforward filtered-reference LMS controller with leakage (plain or transform-domain modified form), at 1600 Hz" version="1.0" generationTool="avcosim" variableNamingConvention="flat">
    <CoSimulation modelIdentifier="FxlmsController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <DefaultExperiment startTime="0" stopTime="60" stepSize="0.000625"/>
    <ModelVariables>
        <Float64 name="x" valueReference="0" description="reference signal" causality="input" variability="continuous" start="0"/>
        <Float64 name="e" valueReference="1" description="residual at the error sensor" causality="input" variability="continuous" start="0"/>
        <Float64 name="u" valueReference="2" description="control command (computed at each step from x and e)" causality="output" variability="continuous"/>
        <Int32 name="length" valueReference="3" description="number of control filter taps" causality="parameter" variability="fixed" start="500"/>
        <Float64 name="stepSize" valueReference="4" description="step size mu (divided by eps + ||x&apos;||^2 when normalised)" causality="parameter" variability="fixed" start="0.002"/>
        <Float64 name="leakage" valueReference="5" description="leakage factor in (0, 1]; 1: no leakage" causality="parameter" variability="fixed" start="1"/>
        <Boolean name="normalised" valueReference="6" description="true: normalise the step by the filtered-reference power" causality="parameter" variability="fixed" start="true"/>
        <Float64 name="regularisation" valueReference="7" description="eps of the normalised step" causality="parameter" variability="fixed" start="1e-06"/>
        <String name="secondaryPathFile" valueReference="8" description="FIR file of the secondary-path estimate u -&gt; e (relative to resources/ or absolute; default secondary_path_800.json). resources/ holds the adaptive-study plant&apos;s secondary path u -&gt; am2 identified by NLMS: secondary_path_800.json (800 taps), secondary_path_1600.json (1600 taps)" causality="parameter" variability="fixed">
            <Start value="secondary_path_800.json"/>
        </String>
        <Float64 name="enableTime" valueReference="9" description="time from which the controller adapts and acts (u = 0 before)" causality="parameter" variability="fixed" unit="s" start="0"/>
        <Boolean name="transformDomain" valueReference="10" description="true: modified filtered-x LMS on the sliding DFT of the reference, step normalised per bin (stepSize in (0, 2), regularisation a fraction of the mean bin power)" causality="parameter" variability="fixed" start="false"/>
        <Float64 name="powerWindow" valueReference="11" description="transform-domain form: time constant of the per-bin power estimates, in samples" causality="parameter" variability="fixed" start="1600"/>
        <String name="couplingPathFile" valueReference="12" description="transform-domain form: FIR file of the feedback-coupling estimate u -&gt; x, removed from the reference (relative to resources/ or absolute; empty, the default: the reference as measured). resources/ holds the adaptive-study plant&apos;s coupling path u -&gt; am1 identified by NLMS: coupling_path_1600.json (1600 taps)" causality="parameter" variability="fixed">
            <Start value=""/>
        </String>
        <Float64 name="time" valueReference="13" description="simulation time (the independent variable)" causality="independent" variability="continuous"/>
    </ModelVariables>
    <ModelStructure>
        <Output valueReference="2" dependencies=""/>
        <InitialUnknown valueReference="2"/>
    </ModelStructure>
</fmiModelDescription>
