<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FeedbackFxlmsController" guid="{3f6a2c51-7d0e-4b8a-9c13-a1d5e0b20403}" description="Feedback FxLMS controller (reference regenerated from the residual), at 1600 Hz" version="1.0" generationTool="avcosim" variableNamingConvention="flat" numberOfEventIndicators="0">
    <CoSimulation modelIdentifier="FeedbackFxlmsController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="false" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
        <ScalarVariable name="e" valueReference="0" description="residual at the error sensor" causality="input" variability="continuous">
            <Real start="0"/>
        </ScalarVariable>
        <ScalarVariable name="u" valueReference="1" description="control command (computed at each step from e)" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="regeneratedReference" valueReference="2" description="disturbance estimate e - S_hat u fed to the FxLMS filter" causality="output" variability="continuous">
            <Real/>
        </ScalarVariable>
        <ScalarVariable name="length" valueReference="3" description="number of control filter taps" causality="parameter" variability="fixed">
            <Integer start="800"/>
        </ScalarVariable>
        <ScalarVariable name="stepSize" valueReference="4" description="step size mu (divided by eps + ||x&apos;||^2 when normalised)" causality="parameter" variability="fixed">
            <Real start="0.002"/>
        </ScalarVariable>
        <ScalarVariable name="leakage" valueReference="5" description="leakage factor in (0, 1]; 1: no leakage" causality="parameter" variability="fixed">
            <Real start="1"/>
        </ScalarVariable>
        <ScalarVariable name="normalised" valueReference="6" description="true: normalise the step by the filtered-reference power" causality="parameter" variability="fixed">
            <Boolean start="true"/>
        </ScalarVariable>
        <ScalarVariable name="regularisation" valueReference="7" description="eps of the normalised step" causality="parameter" variability="fixed">
            <Real start="1e-06"/>
        </ScalarVariable>
        <ScalarVariable name="secondaryPathFile" valueReference="8" description="FIR file of the secondary-path estimate u -&gt; e (relative to resources/ or absolute; default secondary_path_1600.json). resources/ holds the adaptive-study plant&apos;s secondary path u -&gt; am2 identified by NLMS: secondary_path_800.json (800 taps), secondary_path_1600.json (1600 taps)" causality="parameter" variability="fixed">
            <String start="secondary_path_1600.json"/>
        </ScalarVariable>
        <ScalarVariable name="enableTime" valueReference="9" description="time from which the controller adapts and acts (u = 0 before)" causality="parameter" variability="fixed">
            <Real unit="s" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="transformDomain" valueReference="10" description="true: modified filtered-x LMS on the sliding DFT of the reference, step normalised per bin (stepSize in (0, 2), regularisation a fraction of the mean bin power)" causality="parameter" variability="fixed">
            <Boolean start="false"/>
        </ScalarVariable>
        <ScalarVariable name="powerWindow" valueReference="11" description="transform-domain form: time constant of the per-bin power estimates, in samples" causality="parameter" variability="fixed">
            <Real start="1600"/>
        </ScalarVariable>
    </ModelVariables>
    <ModelStructure>
        <Outputs>
            <Unknown index="2" dependencies=""/>
            <Unknown index="3" dependencies=""/>
        </Outputs>
        <InitialUnknowns>
            <Unknown index="2"/>
            <Unknown index="3"/>
        </InitialUnknowns>
    </ModelStructure>
</fmiModelDescription>
