<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MarineDiesel" guid="{273f7070-8e74-8e45-b424-6354a49302bb}" description="MAN B&amp;W 6S60MC marine two-stroke diesel: mean value engine model with crank-angle cylinders. fmi2DoStep accepts communication steps up to 3600 s (longer ones: fmi2Error, split them)." version="0.1.0" license="MIT" generationTool="MarineDiesel package-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MarineDiesel" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="0.00001"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/J">
      <BaseUnit m="-2" s="2"/>
      <DisplayUnit name="g/kWh" factor="3600000000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="Power">
      <Real quantity="Power" unit="W" displayUnit="kW"/>
    </SimpleType>
    <SimpleType name="Pressure">
      <Real quantity="Pressure" unit="Pa" displayUnit="bar"/>
    </SimpleType>
    <SimpleType name="ThermodynamicTemperature">
      <Real quantity="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    </SimpleType>
    <SimpleType name="MassFlowRate">
      <Real quantity="MassFlowRate" unit="kg/s"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="SpecificFuelConsumption">
      <Real quantity="SpecificFuelConsumption" unit="kg/J" displayUnit="g/kWh"/>
    </SimpleType>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always reported)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always reported)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logEvents" description="Mode changes, parameter application, resource location"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="fuelIndex" valueReference="1" description="Fuel index (rack), 1 = rated fuel per cycle; with the governor on, the upper rack limit" causality="input" variability="continuous">
      <Real start="1.1" min="0" max="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="loadTorque" valueReference="2" description="External load torque on the shaft (added to the propeller law if enabled)" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" start="0" min="-10000000" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="speedSetpoint" valueReference="3" description="Governor speed setpoint" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm" start="10.995574287564276" min="0" max="15"/>
    </ScalarVariable>
    <ScalarVariable name="governorEnabled" valueReference="10" description="Rack from the PI governor (fuelIndex is then the upper limit)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="propellerLawLoad" valueReference="11" description="Add the built-in propeller law to loadTorque" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="initialSpeed" valueReference="12" description="Shaft speed at start" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm" start="10.995574287564276" min="0" max="12.042771838760874"/>
    </ScalarVariable>
    <ScalarVariable name="ambientTemperature" valueReference="13" description="Ambient (compressor inlet) air temperature" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" start="298.15" min="250" max="330"/>
    </ScalarVariable>
    <ScalarVariable name="ambientPressure" valueReference="14" description="Ambient pressure" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Pressure" unit="Pa" displayUnit="bar" start="100000" min="80000" max="110000"/>
    </ScalarVariable>
    <ScalarVariable name="coolingWaterTemperature" valueReference="15" description="Intercooler cooling water inlet temperature" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC" start="298.15" min="273" max="320"/>
    </ScalarVariable>
    <ScalarVariable name="governorGain" valueReference="16" description="PI governor gain: rack per unit relative speed error" causality="parameter" variability="fixed" initial="exact">
      <Real start="15" min="0.1" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="governorIntegralTime" valueReference="17" description="PI governor integral time" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Time" unit="s" start="3" min="0.05" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="shaftSpeed" valueReference="100" description="Crankshaft speed" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="brakeTorque" valueReference="101" description="Brake (shaft) torque" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="brakePower" valueReference="102" description="Brake power" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power" unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="indicatedPower" valueReference="103" description="Indicated power" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power" unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="bmep" valueReference="104" description="Brake mean effective pressure" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Pressure" unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="fuelMassFlow" valueReference="105" description="Fuel mass flow, all cylinders" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MassFlowRate" unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="sfoc" valueReference="106" description="Specific fuel oil consumption" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="SpecificFuelConsumption" unit="kg/J" displayUnit="g/kWh"/>
    </ScalarVariable>
    <ScalarVariable name="fuelIndexActual" valueReference="107" description="Rack after governor and limiters" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="scavengePressure" valueReference="108" description="Scavenge air receiver pressure" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Pressure" unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="scavengeTemperature" valueReference="109" description="Scavenge air receiver temperature" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="exhaustReceiverPressure" valueReference="110" description="Exhaust receiver pressure" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Pressure" unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="exhaustReceiverTemperature" valueReference="111" description="Exhaust receiver temperature" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="turbineOutletTemperature" valueReference="112" description="Turbine outlet temperature" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="ThermodynamicTemperature" unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="turbochargerSpeed" valueReference="113" description="Turbocharger rotor speed" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="excessAirRatio" valueReference="114" description="Excess air ratio (lambda)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="crankAngle" valueReference="115" description="Crank angle, 0..2 pi, cylinder 1 TDC = 0" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="compressorPressureRatio" valueReference="116" description="Compressor total pressure ratio" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="compressorMassFlow" valueReference="117" description="Compressor air mass flow" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MassFlowRate" unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="compressorEfficiency" valueReference="118" description="Compressor isentropic efficiency" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="turbineMassFlow" valueReference="119" description="Turbine gas mass flow" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MassFlowRate" unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="cylinderAirFlow" valueReference="120" description="Air mass flow through the cylinders" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="MassFlowRate" unit="kg/s"/>
    </ScalarVariable>
    <ScalarVariable name="indicatedTorque" valueReference="121" description="Indicated torque" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="frictionTorque" valueReference="122" description="Friction torque" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="loadTorqueTotal" valueReference="123" description="Total load torque (external + propeller law)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="indicatedEfficiency" valueReference="124" description="Indicated efficiency" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="fuelPerCycle" valueReference="125" description="Fuel injected per cylinder per cycle" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Mass" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="blowerOn" valueReference="200" description="Auxiliary blower running" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="surge" valueReference="201" description="Compressor left of the surge line (flow clamped)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="overspeedTrip" valueReference="202" description="Fuel cut by the overspeed protection" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
