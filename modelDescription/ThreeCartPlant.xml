<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ThreeCartPlant" guid="{050330d0-7d4a-47c5-bb66-71ca0f3cc034}" description="Three carts between two walls joined by springs and dampers (structure from a URDF file), an actuator force on one cart, a disturbance force on another, accelerometers with noise" version="1.0" generationTool="avcosim" variableNamingConvention="flat" numberOfEventIndicators="0">
    <CoSimulation modelIdentifier="ThreeCartPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
    <UnitDefinitions>
        <Unit name="m">
            <BaseUnit m="1"/>
        </Unit>
        <Unit name="m/s">
            <BaseUnit m="1" s="-1"/>
        </Unit>
        <Unit name="m/s2">
            <BaseUnit m="1" s="-2"/>
        </Unit>
        <Unit name="N">
            <BaseUnit kg="1" m="1" s="-2"/>
        </Unit>
        <Unit name="s">
            <BaseUnit s="1"/>
        </Unit>
        <Unit name="N/m">
            <BaseUnit kg="1" s="-2"/>
        </Unit>
        <Unit name="N.s/m">
            <BaseUnit kg="1" s="-1"/>
        </Unit>
        <Unit name="kg">
            <BaseUnit kg="1"/>
        </Unit>
        <Unit name="1/s">
            <BaseUnit s="-1"/>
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
        <ScalarVariable name="u" valueReference="0" description="actuator command; the actuator turns it into the force fs through actuatorGain/(s + actuatorPole)" causality="input" variability="continuous">
            <Real unit="N" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="d" valueReference="1" description="disturbance force on the structure&apos;s disturbance cart" causality="input" variability="continuous">
            <Real unit="N" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="x1" valueReference="2" description="displacement of cart 1" causality="output" variability="continuous">
            <Real unit="m"/>
        </ScalarVariable>
        <ScalarVariable name="x2" valueReference="3" description="displacement of cart 2" causality="output" variability="continuous">
            <Real unit="m"/>
        </ScalarVariable>
        <ScalarVariable name="x3" valueReference="4" description="displacement of cart 3" causality="output" variability="continuous">
            <Real unit="m"/>
        </ScalarVariable>
        <ScalarVariable name="v1" valueReference="5" description="velocity of cart 1" causality="output" variability="continuous">
            <Real unit="m/s"/>
        </ScalarVariable>
        <ScalarVariable name="v2" valueReference="6" description="velocity of cart 2" causality="output" variability="continuous">
            <Real unit="m/s"/>
        </ScalarVariable>
        <ScalarVariable name="v3" valueReference="7" description="velocity of cart 3" causality="output" variability="continuous">
            <Real unit="m/s"/>
        </ScalarVariable>
        <ScalarVariable name="a1" valueReference="8" description="acceleration of cart 1" causality="output" variability="continuous">
            <Real unit="m/s2"/>
        </ScalarVariable>
        <ScalarVariable name="a2" valueReference="9" description="acceleration of cart 2" causality="output" variability="continuous">
            <Real unit="m/s2"/>
        </ScalarVariable>
        <ScalarVariable name="a3" valueReference="10" description="acceleration of cart 3" causality="output" variability="continuous">
            <Real unit="m/s2"/>
        </ScalarVariable>
        <ScalarVariable name="am1" valueReference="11" description="accelerometer am1: acceleration of its cart plus sensor noise" causality="output" variability="continuous">
            <Real unit="m/s2"/>
        </ScalarVariable>
        <ScalarVariable name="am2" valueReference="12" description="accelerometer am2: acceleration of its cart plus sensor noise" causality="output" variability="continuous">
            <Real unit="m/s2"/>
        </ScalarVariable>
        <ScalarVariable name="am3" valueReference="13" description="accelerometer am3: acceleration of its cart plus sensor noise" causality="output" variability="continuous">
            <Real unit="m/s2"/>
        </ScalarVariable>
        <ScalarVariable name="fs" valueReference="14" description="actuator force on the actuator&apos;s cart" causality="output" variability="continuous">
            <Real unit="N"/>
        </ScalarVariable>
        <ScalarVariable name="structure" valueReference="15" description="robust_study or adaptive_study (shipped in resources/), or a URDF file: relative to resources/, an absolute path or a file: URI" causality="parameter" variability="fixed" initial="exact">
            <String start="robust_study"/>
        </ScalarVariable>
        <ScalarVariable name="m1" valueReference="16" description="mass of cart 1 (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="kg" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="m2" valueReference="17" description="mass of cart 2 (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="kg" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="m3" valueReference="18" description="mass of cart 3 (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="kg" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="k" valueReference="19" description="stiffness of every spring (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="b" valueReference="20" description="damping of every spring (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N.s/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="k1" valueReference="21" description="stiffness of spring 1 of the structure file, over k (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="k2" valueReference="22" description="stiffness of spring 2 of the structure file, over k (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="k3" valueReference="23" description="stiffness of spring 3 of the structure file, over k (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="k4" valueReference="24" description="stiffness of spring 4 of the structure file, over k (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="b1" valueReference="25" description="damping of spring 1 of the structure file, over b (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N.s/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="b2" valueReference="26" description="damping of spring 2 of the structure file, over b (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N.s/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="b3" valueReference="27" description="damping of spring 3 of the structure file, over b (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N.s/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="b4" valueReference="28" description="damping of spring 4 of the structure file, over b (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="N.s/m" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="actuatorGain" valueReference="29" description="actuator gain (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="1/s" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="actuatorPole" valueReference="30" description="actuator pole (0: the structure file&apos;s value)" causality="parameter" variability="fixed" initial="exact">
            <Real unit="1/s" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="inputDelay" valueReference="31" description="transport delay on u; a multiple of the communication step delays by exactly that many steps" causality="parameter" variability="fixed" initial="exact">
            <Real unit="s" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="delayBufferLength" valueReference="32" description="how many steps the delay buffer can span (inputDelay / step)" causality="parameter" variability="fixed" initial="exact">
            <Integer start="4096"/>
        </ScalarVariable>
        <ScalarVariable name="sensorNoiseStd" valueReference="33" description="standard deviation of each accelerometer&apos;s white noise" causality="parameter" variability="fixed" initial="exact">
            <Real unit="m/s2" start="0"/>
        </ScalarVariable>
        <ScalarVariable name="noiseSeed" valueReference="34" description="seed of the sensor noise" causality="parameter" variability="fixed" initial="exact">
            <Integer start="1"/>
        </ScalarVariable>
        <ScalarVariable name="integrator" valueReference="35" description="exact (zero-order-hold map, linear structures), cvode, or auto: exact when the structure is linear, cvode otherwise" causality="parameter" variability="fixed" initial="exact">
            <String start="auto"/>
        </ScalarVariable>
        <ScalarVariable name="relTol" valueReference="36" description="CVODE relative tolerance, unless fmi2SetupExperiment defines a tolerance, which is then used instead" causality="parameter" variability="fixed" initial="exact">
            <Real start="1e-08"/>
        </ScalarVariable>
        <ScalarVariable name="absTol" valueReference="37" description="CVODE absolute tolerance" causality="parameter" variability="fixed" initial="exact">
            <Real start="1e-12"/>
        </ScalarVariable>
    </ModelVariables>
    <ModelStructure>
        <Outputs>
            <Unknown index="3" dependencies=""/>
            <Unknown index="4" dependencies=""/>
            <Unknown index="5" dependencies=""/>
            <Unknown index="6" dependencies=""/>
            <Unknown index="7" dependencies=""/>
            <Unknown index="8" dependencies=""/>
            <Unknown index="9" dependencies="2"/>
            <Unknown index="10" dependencies="2"/>
            <Unknown index="11" dependencies="2"/>
            <Unknown index="12" dependencies="2"/>
            <Unknown index="13" dependencies="2"/>
            <Unknown index="14" dependencies="2"/>
            <Unknown index="15" dependencies=""/>
        </Outputs>
        <InitialUnknowns>
            <Unknown index="3"/>
            <Unknown index="4"/>
            <Unknown index="5"/>
            <Unknown index="6"/>
            <Unknown index="7"/>
            <Unknown index="8"/>
            <Unknown index="9"/>
            <Unknown index="10"/>
            <Unknown index="11"/>
            <Unknown index="12"/>
            <Unknown index="13"/>
            <Unknown index="14"/>
            <Unknown index="15"/>
        </InitialUnknowns>
    </ModelStructure>
</fmiModelDescription>
