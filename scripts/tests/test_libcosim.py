"""The FMU loaded and stepped by OSP's libcosim (libcosimpy)."""
import math

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from fmu_paths import RPM

NS = 1_000_000_000  # nanoseconds per second

log_output_level(CosimLogLevel.WARNING)


def test_libcosim_steps_the_engine_to_a_new_setpoint(fmu):
    ex = CosimExecution.from_step_size(step_size=int(0.01 * NS))  # libcosim counts nanoseconds
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="engine"))
    assert idx >= 0
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    ex.real_initial_value(idx, vr["speedSetpoint"], 90.0 * RPM)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(60.0 * NS))
    speed, power = obs.last_real_values(idx, [vr["shaftSpeed"], vr["brakePower"]])
    assert math.isfinite(speed) and math.isfinite(power)
    assert abs(speed / RPM - 90.0) < 0.5, speed / RPM
    assert ex.status().current_time == int(60.0 * NS)
