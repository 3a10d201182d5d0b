<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RlsFeedforwardController" instantiationToken="{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20404}" description="Filtered-reference RLS feedforward controller with feedback-coupling compensation, at 1600 Hz" version="1.0" generationTool="avcosim" variableNamingConvention="flat">
    <CoSimulation modelIdentifier="RlsFeedforwardController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
        <Float64 name="x" valueReference="0" description="measured reference (carries the feedback coupling)" causality="input" variability="continuous" start="0"/>
        <Float64 name="e" valueReference="1" description="residual at the error sensor" causality="input" variability="continuous" start="0"/>
        <Float64 name="u" valueReference="2" description="control command (computed at each step from x and e)" causality="output" variability="continuous"/>
        <Float64 name="compensatedReference" valueReference="3" description="reference with the predicted coupling removed (x when no coupling file)" causality="output" variability="continuous"/>
        <Int32 name="order" valueReference="4" description="number of control filter taps" causality="parameter" variability="fixed" start="70"/>
        <Float64 name="forgettingFactor" valueReference="5" description="lambda in (0, 1]" causality="parameter" variability="fixed" start="1"/>
        <Float64 name="initialInverseCovariance" valueReference="6" description="p0 of P(0) = p0 I, positive" causality="parameter" variability="fixed" start="1"/>
        <String name="secondaryPathFile" valueReference="7" description="FIR file of the secondary-path estimate u -&gt; e (relative to resources/ or absolute; default secondary_path_800.json). resources/ holds the adaptive-study plant&apos;s secondary path u -&gt; am2 identified by NLMS: secondary_path_800.json (800 taps), secondary_path_1600.json (1600 taps)" causality="parameter" variability="fixed">
            <Start value="secondary_path_800.json"/>
        </String>
        <String name="couplingPathFile" valueReference="8" description="FIR file of the feedback-coupling estimate u -&gt; x (relative to resources/ or absolute; default coupling_path_1600.json; empty: no compensation). resources/ holds the adaptive-study plant&apos;s coupling path u -&gt; am1 identified by NLMS: coupling_path_1600.json (1600 taps)" causality="parameter" variability="fixed">
            <Start value="coupling_path_1600.json"/>
        </String>
        <Float64 name="enableTime" valueReference="9" description="time from which the controller adapts and acts (u = 0 before)" causality="parameter" variability="fixed" unit="s" start="0"/>
        <String name="algorithm" valueReference="10" description="least-squares filter: fast (O(order) per sample) or square_root (O(order^2)); the same fit (at forgettingFactor &lt; 1 the fast form&apos;s prior is P(0) = p0 diag(1, lambda, ..., lambda^(order-1)))" causality="parameter" variability="fixed">
            <Start value="fast"/>
        </String>
        <Float64 name="time" valueReference="11" description="simulation time (the independent variable)" causality="independent" variability="continuous"/>
    </ModelVariables>
    <ModelStructure>
        <Output valueReference="2" dependencies=""/>
        <Output valueReference="3" dependencies=""/>
        <InitialUnknown valueReference="2"/>
        <InitialUnknown valueReference="3"/>
    </ModelStructure>
</fmiModelDescription>
