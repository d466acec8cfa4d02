<?xml version="1.0" encoding="UTF-8"?>
<!-- The engine driving a Wageningen B-series propeller that pushes a hull in surge, for OSP's
     libcosim. scripts/voyage.py copies this file beside the FMUs (and the engine's
     MarineDiesel_OspModelDescription.xml) and fills in the start values it computes. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>@STEP@</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="engine" source="MarineDiesel.fmu">
      <InitialValues>
        <InitialValue variable="governorEnabled"><Boolean value="true"/></InitialValue>
        <InitialValue variable="propellerLawLoad"><Boolean value="false"/></InitialValue>
        <InitialValue variable="initialSpeed"><Real value="@INITIAL_SPEED@"/></InitialValue>
        <InitialValue variable="speedSetpoint"><Real value="@INITIAL_SPEED@"/></InitialValue>
        <InitialValue variable="fuelIndex"><Real value="1.1"/></InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="propeller" source="Propeller.fmu"/>
    <Simulator name="hull" source="Hull.fmu">
      <InitialValues>
        <InitialValue variable="initialSpeed"><Real value="@SHIP_SPEED@"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="engine" name="shaftSpeed"/>
      <Variable simulator="propeller" name="shaftSpeed"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="propeller" name="torque"/>
      <Variable simulator="engine" name="loadTorque"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="propeller" name="thrust"/>
      <Variable simulator="hull" name="thrust"/>
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="hull" name="shipSpeed"/>
      <Variable simulator="propeller" name="shipSpeed"/>
    </VariableConnection>
  </Connections>
</OspSystemStructure>
