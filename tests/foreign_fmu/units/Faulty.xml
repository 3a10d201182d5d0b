<?xml version="1.0" encoding="UTF-8"?>
<!-- A Co-Simulation-only FMU that misbehaves on purpose from faultTime on (see faulty.c). -->
<fmiModelDescription fmiVersion="2.0" modelName="Faulty" guid="{d4b1c7a2-0f3e-4c55-9e21-6a8b2d1f0003}"
                     variableNamingConvention="flat" generationTool="handwritten C">
  <CoSimulation modelIdentifier="Faulty" canHandleVariableCommunicationStepSize="true"
                canInterpolateInputs="false" maxOutputDerivativeOrder="0"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="FaultKind" description="what the unit does from faultTime on">
      <Enumeration>
        <Item name="none" value="1" description="steps normally"/>
        <Item name="discard" value="2" description="returns fmi2Discard half way through the step"/>
        <Item name="error" value="3" description="returns fmi2Error"/>
        <Item name="fatal" value="4" description="returns fmi2Fatal"/>
        <Item name="crash" value="5" description="stores to an unmapped address in fmi2DoStep"/>
        <Item name="hang" value="6" description="never returns from fmi2DoStep"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <DefaultExperiment stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="faultTime" valueReference="1" causality="parameter" variability="fixed">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" description="the time the unit has reached">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="fault" valueReference="0" causality="parameter" variability="fixed">
      <Enumeration declaredType="FaultKind" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
