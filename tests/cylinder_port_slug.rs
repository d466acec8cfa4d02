//! The port slug (doc/MODEL.md (154)): the gas a cylinder blows into its ports as they open
//! comes back in first, and the flows the receivers get keep the engine's energy.

use marine_diesel::config::CylinderParams;
use marine_diesel::cylinder::{representative_boundary, Cylinder};
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// At MCR on the representative boundary, over one cycle after three: the ports take gas out
/// as they open and give it back before they close (but a thousandth, the smooth end's tail, which
/// waits in the ports for the next cycle); the cycle's energy closes on the
/// flows fed to the receivers (sensible enthalpies, what came from the scavenge receiver):
/// fresh air in + heat released - wall heat - work = exhaust out, within 0.1 % of the heat
/// released (the temperature form's integration error) (without the slug the gas blown into the ports, some tenths of a megajoule a cycle,
/// was lost; fed as absolute enthalpies the exhaust carried R 298.15 K per kg too much).
#[test]
fn the_port_slug_returns_the_gas_it_took() {
    let b = representative_boundary(1.0);
    let mut c = Cylinder::new(CylinderParams::default(), 0.0);
    c.reset(&b, PI);
    for _ in 0..3 * 360 {
        c.advance(DEG, &b);
    }
    let cycles = c.cycles();
    // fresh air in (kg, J), exhaust out (kg, J)
    let mut total = [0.0f64; 4];
    let (mut most, mut at_port_closing) = (0.0f64, f64::NAN);
    for _ in 0..360 {
        let f = c.advance(DEG, &b);
        for (t, v) in total.iter_mut().zip([
            f.scav_mass_in,
            f.scav_enthalpy_in,
            f.exh_mass_out,
            f.exh_enthalpy_out,
        ]) {
            *t += v;
        }
        most = most.max(c.port_slug_mass());
        // the ports close some 40 deg after BDC; 60 deg after it they are shut
        let after_bdc = (c.crank_angle() - PI).rem_euclid(2.0 * PI);
        if (after_bdc - 60.0 * DEG).abs() < 0.5 * DEG {
            at_port_closing = c.port_slug_mass();
        }
    }
    assert_eq!(c.cycles(), cycles + 1);
    let r = *c.last_cycle();
    eprintln!(
        "port slug at MCR: at most {most:.4} kg of a {:.3} kg charge, {at_port_closing} kg once \
         the ports are shut",
        r.trapped_mass
    );
    assert!(most > 0.02 * r.trapped_mass, "{most}");
    assert!(at_port_closing < 1e-3 * most, "{at_port_closing}");
    // the fuel's mass joins the charge at u = 0, so its products leave carrying R 298.15 K per
    // kg below their sensible enthalpy
    let fuel_flow_work = marine_diesel::physics::gas::R_AIR * 298.15 * r.fuel_mass;
    let balance = total[1] + r.heat_release - r.wall_heat - r.work - fuel_flow_work - total[3];
    eprintln!(
        "energy over the cycle: {balance:.0} J of {:.0} J released",
        r.heat_release
    );
    assert!(balance.abs() < 1e-3 * r.heat_release, "{balance}");
    // what the receivers exchange, mass for mass
    let mass = total[0] + r.fuel_mass - total[2];
    assert!(mass.abs() < 1e-3 * total[2], "{mass}");
}
