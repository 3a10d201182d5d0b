<?xml version="1.0" encoding="UTF-8"?>
<!-- A Co-Simulation-only FMU with an Integer output, an Enumeration parameter, a tunable
     parameter, a local variable and an output with direct feedthrough. -->
<fmiModelDescription fmiVersion="2.0" modelName="Stair" guid="{d4b1c7a2-0f3e-4c55-9e21-6a8b2d1f0002}"
                     variableNamingConvention="structured" generationTool="handwritten C">
  <CoSimulation modelIdentifier="Stair" canHandleVariableCommunicationStepSize="true"
                canInterpolateInputs="false" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Direction" description="which way the stair goes">
      <Enumeration>
        <Item name="up" value="1" description="count up"/>
        <Item name="down" value="2" description="count down"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <DefaultExperiment stopTime="2" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="counter" valueReference="0" causality="output" variability="discrete"><Integer/></ScalarVariable>
    <ScalarVariable name="direction" valueReference="1" causality="parameter" variability="fixed">
      <Enumeration declaredType="Direction" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="1" causality="parameter" variability="fixed">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="offset.u" valueReference="2" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="level[1]" valueReference="3" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="height" valueReference="4" causality="parameter" variability="tunable"><Real start="0.25"/></ScalarVariable>
    <ScalarVariable name="nextTick" valueReference="5" causality="local" variability="discrete"><Real unit="s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="6" dependencies="5" dependenciesKind="constant"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
