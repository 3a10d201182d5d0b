<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by hand in the style other exporters use: both interfaces, type definitions,
     structured names, a local derivative, attributes left to their defaults. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Tests.Dahlquist"
  guid="{d4b1c7a2-0f3e-4c55-9e21-6a8b2d1f0001}"
  description="Dahlquist test equation der(x) = -k*x + u"
  author="foreign exporter"
  generationTool="handwritten C"
  generationDateAndTime="2024-01-01T00:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <ModelExchange
    modelIdentifier="Dahlquist"
    completedIntegratorStepNotNeeded="true"
    canNotUseMemoryManagementFunctions="false">
    <SourceFiles>
      <File name="dahlquist.c"/>
      <File name="foreign_fmi2.c"/>
    </SourceFiles>
  </ModelExchange>
  <CoSimulation
    modelIdentifier="Dahlquist"
    canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Modelica.SIunits.Frequency">
      <Real quantity="Frequency" unit="1/s" min="0"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="3.0" tolerance="1e-06" stepSize="0.1"/>
  <VendorAnnotations>
    <Tool name="SomeTool">
      <Settings integrator="rk4" xmlns:st="http://example.org/sometool"/>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="x" valueReference="1" causality="output" initial="exact" description="the state">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="der(x)" valueReference="2">
      <Real derivative="2"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="k" valueReference="3" causality="parameter" variability="fixed">
      <Real declaredType="Modelica.SIunits.Frequency" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="u" valueReference="4" causality="input">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 6: Integer value references are numbered on their own -->
    <ScalarVariable name="solver.substeps" valueReference="0" causality="parameter" variability="fixed">
      <Integer start="10" min="1"/>
      <Annotations>
        <Tool name="SomeTool">
          <Dialog group="Solver"/>
        </Tool>
      </Annotations>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="3" dependencies="2 5" dependenciesKind="fixed constant"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies="2 4 5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
