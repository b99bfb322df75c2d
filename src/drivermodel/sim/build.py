"""Building the parts of one run from its scenario: the traffic's configuration, the seeded
generators, the loop's settings, the ego's vehicle and its driver. Nothing here runs."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from drivermodel.scenario import Scenario
from drivermodel.sim.loop import LoopSettings

if TYPE_CHECKING:
    from drivermodel.drivers.base import Driver, DriverContext
    from drivermodel.traffic.config import TrafficConfig
    from drivermodel.traffic.session import TrafficSession
    from drivermodel.vehicle.params import VehicleParams
    from drivermodel.vehicle.vehicle import Vehicle


def traffic_config(scenario: Scenario, output_dir: Path | None) -> TrafficConfig:
    """The traffic session's configuration: the scenario's own validated models of the demand
    and the ego, the flows at their final rates (``demand.scale`` applied)."""
    from drivermodel.traffic.config import TrafficConfig

    d = scenario.demand
    flows = tuple(
        f.model_copy(update={"veh_per_hour": f.veh_per_hour * d.scale})
        for f in d.flows
        if f.veh_per_hour * d.scale > 0
    )
    return TrafficConfig(
        net_file=scenario.net_file,
        trial=d.trial,
        vehicles=d.vehicles,
        flows=flows,
        vtypes=dict(d.vtypes),
        ego=scenario.ego,
        step_length=scenario.rates.traffic_step,
        seed=scenario.run.seed,
        violator_probability=d.violator_probability,
        allway_stop_wait=d.allway_stop_wait,
        output_dir=output_dir,
        fcd=scenario.output.fcd,
        ssm=scenario.output.ssm,
        end_time=scenario.ego.insert_time + scenario.run.duration + 10.0,
    )


def vehicle_params(scenario: Scenario) -> VehicleParams:
    """The ego's vehicle parameters, with its footprint taken from the scenario's ego vType."""
    from drivermodel.vehicle.params import VehicleParams

    vp = VehicleParams()
    return dataclasses.replace(vp, length=scenario.ego.vtype.length, width=scenario.ego.vtype.width)


def loop_settings(scenario: Scenario) -> LoopSettings:
    r = scenario.rates
    return LoopSettings(
        traffic_step=r.traffic_step,
        control_step=r.control_step,
        body_step=r.body_step,
        duration=scenario.run.duration,
        after_exit=scenario.run.after_exit,
        record_every_control_step=scenario.output.record == "control",
    )


@dataclass
class RunParts:
    """The parts of one run before it starts. The driver and the vehicle are made once the
    traffic has started (the ego's insertion speed is SUMO's)."""

    scenario: Scenario
    settings: LoopSettings
    vehicle: VehicleParams
    traffic: TrafficSession  # not started
    driver_rng: np.random.Generator
    network: str  # the network variant, or the network file's stem

    def driver_context(self) -> DriverContext:
        from drivermodel.drivers.base import DriverContext

        path, r = self.traffic.ego_path, self.scenario.rates
        return DriverContext(
            path_xy=path.xy,
            path_s=path.s,
            stop_line_s=path.stop_line_s,
            junction_exit_s=path.junction_exit_s,
            vehicle=self.vehicle,
            traffic_step=r.traffic_step,
            control_step=r.control_step,
            body_step=r.body_step,
            rng=self.driver_rng,
            network=self.network,
        )

    def make_driver(self) -> Driver:
        from drivermodel.drivers import make_driver

        d = self.scenario.driver
        return make_driver(d.name, d.typed_params(), self.driver_context())

    def make_vehicle(self) -> Vehicle:
        """The ego's vehicle where and as fast as SUMO inserted it (after ``traffic.start``)."""
        from drivermodel.vehicle.vehicle import Vehicle

        xf, yf, heading = self.traffic.ego_initial_pose()
        return Vehicle.from_front_bumper(
            self.vehicle, xf, yf, heading, self.traffic.ego_initial_speed
        )


def build_run(scenario: Scenario, sumo_dir: Path | None) -> RunParts:
    """The parts of one run; SUMO writes its outputs to ``sumo_dir``. The traffic and the
    driver draw from generators spawned from the scenario's seed, one each."""
    from drivermodel.traffic import TrafficSession

    seeds = np.random.SeedSequence(scenario.run.seed).spawn(2)
    traffic_rng, driver_rng = (np.random.default_rng(s) for s in seeds)
    n = scenario.network
    return RunParts(
        scenario=scenario,
        settings=loop_settings(scenario),
        vehicle=vehicle_params(scenario),
        traffic=TrafficSession(traffic_config(scenario, sumo_dir), traffic_rng),
        driver_rng=driver_rng,
        network=n.variant if n.net_file is None else scenario.net_file.stem,
    )
