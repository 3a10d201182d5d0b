<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FeedbackFxlmsController" instantiationToken="{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20403}" description="Feedback FxLMS controller (reference regenerated from the residual), at 1600 Hz" version="1.0" generationTool="avcosim" variableNamingConvention="flat">
    <CoSimulation modelIdentifier="FeedbackFxlmsController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
        <Float64 name="e" valueReference="0" description="residual at the error sensor" causality="input" variability="continuous" start="0"/>
        <Float64 name="u" valueReference="1" description="control command (computed at each step from e)" causality="output" variability="continuous"/>
        <Float64 name="regeneratedReference" valueReference="2" description="disturbance estimate e - S_hat u fed to the FxLMS filter" causality="output" variability="continuous"/>
        <Int32 name="length" valueReference="3" description="number of control filter taps" causality="parameter" variability="fixed" start="800"/>
        <Float64 name="stepSize" valueReference="4" description="step size mu (divided by eps + ||x&apos;||^2 when normalised)" causality="parameter" variability="fixed" start="0.002"/>
        <Float64 name="leakage" valueReference="5" description="leakage factor in (0, 1]; 1: no leakage" causality="parameter" variability="fixed" start="1"/>
        <Boolean name="normalised" valueReference="6" description="true: normalise the step by the filtered-reference power" causality="parameter" variability="fixed" start="true"/>
        <Float64 name="regularisation" valueReference="7" description="eps of the normalised step" causality="parameter" variability="fixed" start="1e-06"/>
        <String name="secondaryPathFile" valueReference="8" description="FIR file of the secondary-path estimate u -&gt; e (relative to resources/ or absolute; default secondary_path_1600.json). resources/ holds the adaptive-study plant&apos;s secondary path u -&gt; am2 identified by NLMS: secondary_path_800.json (800 taps), secondary_path_1600.json (1600 taps)" causality="parameter" variability="fixed">
            <Start value="secondary_path_1600.json"/>
        </String>
        <Float64 name="enableTime" valueReference="9" description="time from which the controller adapts and acts (u = 0 before)" causality="parameter" variability="fixed" unit="s" start="0"/>
        <Boolean name="transformDomain" valueReference="10" description="true: modified filtered-x LMS on the sliding DFT of the reference, step normalised per bin (stepSize in (0, 2), regularisation a fraction of the mean bin power)" causality="parameter" variability="fixed" start="false"/>
        <Float64 name="powerWindow" valueReference="11" description="transform-domain form: time constant of the per-bin power estimates, in samples" causality="parameter" variability="fixed" start="1600"/>
        <Float64 name="time" valueReference="12" description="simulation time (the independent variable)" causality="independent" variability="continuous"/>
    </ModelVariables>
    <ModelStructure>
        <Output valueReference="1" dependencies=""/>
        <Output valueReference="2" dependencies=""/>
        <InitialUnknown valueReference="1"/>
        <InitialUnknown valueReference="2"/>
    </ModelStructure>
</fmiModelDescription>
