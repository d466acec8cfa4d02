//! The constants the calibration frees, each with the measured quantities that inform it. The
//! subset is chosen so that every freed constant has a quantity of its own that it moves most:
//! the volumetric coefficient the air (through the exhaust temperature and the receiver
//! pressures), the compressor's head the rotor speed at a pressure ratio, the compressor's
//! efficiency the scavenge pressure, the turbine's area the exhaust receiver pressure, its
//! efficiency the temperature after it, the indicated efficiency the SFOC (its peak's speed
//! and its curvature over speed the SFOC's changes against MCR, on three points), the exhaust
//! constant the receiver temperature, the VIT start of injection p_max, the compression ratio
//! p_comp (where the scavenge pressure is measured too; else the reference's ratio stays), an
//! exhaust gas bypass's area (where the sheet declares one) the receiver pressure and the
//! temperature after the turbocharger of points on both sides of its opening.
//! Shapes over load (the slope and curvature of eta_v, the compressor's part-load fall and
//! its peak's speed, the turbine's best blade speed ratio, the Wiebe law) are left as scaled:
//! freed on two load points they run to their bounds (tried on the 7S80ME-C9), as the levels
//! and the shapes trade against each other.
//! A constant none of whose quantities is measured is not freed.

use super::targets::{AGREEMENT, EXHAUST_AGREEMENT, RACK_AGREEMENT, RACK_AT_MCR};
use crate::config::file::Calibration;
use crate::config::EngineSpec;

const DEG: f64 = std::f64::consts::PI / 180.0;

/// One free constant: its key in the calibration file, how to read it from a spec (file units)
/// and write it into a calibration, its scale (the change that counts as one unit of the
/// normalised variable the fit moves) and bounds, and the quantities that inform it.
#[derive(Debug)]
pub struct Free {
    pub key: &'static str,
    pub get: fn(&EngineSpec) -> f64,
    pub set: fn(&mut Calibration, &EngineSpec, f64),
    /// Scale of the normalised variable: relative (a share of the start value) or absolute.
    pub scale: Scale,
    /// Bounds of the constant, file units.
    pub bounds: (f64, f64),
    pub informed_by: &'static [&'static str],
    /// Load points with an informing quantity that the constant needs to be freed: a shape
    /// over load needs three (on two it trades against the levels and runs to its bounds).
    pub min_points: usize,
    /// Quantities that must also be fitted (at some point) for the constant to be freed: what
    /// its informing quantities cannot tell it from.
    pub requires: &'static [&'static str],
    /// Whether the engine has what the constant belongs to (a bypass's area only where the
    /// data sheet declares a bypass).
    pub applies: fn(&EngineSpec) -> bool,
}

fn always(_: &EngineSpec) -> bool {
    true
}

#[derive(Debug, Clone, Copy)]
pub enum Scale {
    Relative(f64),
    Absolute(f64),
}

impl Free {
    /// The scale in file units at the start value `v0`.
    pub fn scale_at(&self, v0: f64) -> f64 {
        match self.scale {
            Scale::Relative(s) => s * v0.abs().max(1e-12),
            Scale::Absolute(s) => s,
        }
    }
}

/// VIT points' start of injection, deg: the fit shifts the three together (one timing level;
/// their spread over the rack stays as calibrated on the reference).
fn vit_mean(s: &EngineSpec) -> f64 {
    s.cylinder.vit_soi.iter().sum::<f64>() / 3.0 / DEG
}

/// What a free constant is unless its entry says otherwise: one load point with an informing
/// quantity frees it, it needs no other quantity fitted, and every engine has it (the other
/// fields every entry gives).
const BASE: Free = Free {
    key: "",
    get: |_| 0.0,
    set: |_, _, _| {},
    scale: Scale::Relative(0.1),
    bounds: (0.0, 1.0),
    informed_by: &[],
    min_points: 1,
    requires: &[],
    applies: always,
};

/// Every constant the calibration can free, in the order of the calibration file.
pub const ALL: &[Free] = &[
    Free {
        key: "delivery.eta_v",
        get: |s| s.delivery.eta_v,
        set: |c, _, v| c.delivery.eta_v = Some(v),
        scale: Scale::Relative(0.1),
        bounds: (0.5, 1.8),
        informed_by: &[
            "exhaust_receiver_temperature_K",
            "exhaust_receiver_pressure_bar",
            "scavenge_pressure_bar",
            "exhaust_gas_kg_s",
            AGREEMENT,
        ],
        ..BASE
    },
    Free {
        key: "delivery.eta_v_slope",
        get: |s| s.delivery.eta_v_slope,
        set: |c, _, v| c.delivery.eta_v_slope = Some(v),
        scale: Scale::Absolute(0.2),
        bounds: (-3.0, 5.0),
        min_points: 3,
        informed_by: &[AGREEMENT],
        ..BASE
    },
    Free {
        key: "delivery.eta_v_curve",
        get: |s| s.delivery.eta_v_curve,
        set: |c, _, v| c.delivery.eta_v_curve = Some(v),
        scale: Scale::Absolute(0.5),
        bounds: (-10.0, 10.0),
        min_points: 3,
        informed_by: &[AGREEMENT],
        ..BASE
    },
    Free {
        key: "combustion.fuel_per_cycle_ref_kg",
        get: |s| s.combustion.fuel_per_cycle_ref,
        set: |c, _, v| c.combustion.fuel_per_cycle_ref_kg = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (1e-5, 10.0),
        informed_by: &[RACK_AT_MCR],
        ..BASE
    },
    Free {
        key: "combustion.eta_i_peak",
        get: |s| s.combustion.eta_i_peak,
        set: |c, _, v| c.combustion.eta_i_peak = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (0.35, 0.70),
        informed_by: &["sfoc_g_kWh", RACK_AGREEMENT],
        ..BASE
    },
    Free {
        key: "combustion.eta_i_peak_speed_rpm",
        get: |s| s.combustion.eta_i_peak_speed,
        set: |c, _, v| c.combustion.eta_i_peak_speed_rpm = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (1.0, 1000.0),
        min_points: 3,
        informed_by: &[RACK_AGREEMENT, "sfoc_change_percent"],
        ..BASE
    },
    Free {
        key: "combustion.eta_i_curvature",
        get: |s| s.combustion.eta_i_curvature,
        set: |c, _, v| c.combustion.eta_i_curvature = Some(v),
        scale: Scale::Absolute(0.1),
        // (4): f(n) = F (1 - C (1 - n / N_pk)^2) is a fall away from the peak, not a rise
        bounds: (0.0, 3.0),
        min_points: 3,
        informed_by: &["sfoc_change_percent"],
        ..BASE
    },
    Free {
        key: "combustion.exhaust_constant_K",
        get: |s| s.combustion.exhaust_constant,
        set: |c, _, v| c.combustion.exhaust_constant_k = Some(v),
        scale: Scale::Relative(0.1),
        bounds: (5_000.0, 25_000.0),
        informed_by: &["exhaust_receiver_temperature_K", EXHAUST_AGREEMENT],
        ..BASE
    },
    Free {
        key: "compressor.h_max",
        get: |s| s.compressor.h_max,
        set: |c, _, v| c.compressor.h_max = Some(v),
        scale: Scale::Relative(0.1),
        bounds: (0.2, 1.2),
        informed_by: &["tc_speed_rpm"],
        ..BASE
    },
    Free {
        key: "compressor.eta_max",
        get: |s| s.compressor.eta_max,
        set: |c, _, v| c.compressor.eta_max = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (0.6, 0.92),
        informed_by: &["scavenge_pressure_bar"],
        ..BASE
    },
    Free {
        key: "compressor.eta_cn",
        get: |s| s.compressor.eta_cn,
        set: |c, _, v| c.compressor.eta_cn = Some(v),
        scale: Scale::Relative(0.2),
        bounds: (0.0, 4.0),
        min_points: 2,
        informed_by: &["specific_exhaust_gas_change_percent"],
        ..BASE
    },
    Free {
        key: "compressor.eta_nu_opt",
        get: |s| s.compressor.eta_nu_opt,
        set: |c, _, v| c.compressor.eta_nu_opt = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (0.6, 1.2),
        min_points: 2,
        informed_by: &["specific_exhaust_gas_change_percent"],
        ..BASE
    },
    Free {
        key: "turbine.area_m2",
        get: |s| s.turbine.area,
        set: |c, _, v| c.turbine.area_m2 = Some(v),
        scale: Scale::Relative(0.1),
        bounds: (1e-3, 1.0),
        informed_by: &["exhaust_receiver_pressure_bar"],
        ..BASE
    },
    Free {
        key: "turbine.eta_max",
        get: |s| s.turbine.eta_max,
        set: |c, _, v| c.turbine.eta_max = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (0.6, 0.92),
        informed_by: &["after_turbine_temperature_K"],
        ..BASE
    },
    Free {
        key: "turbine.bsr_opt",
        get: |s| s.turbine.bsr_opt,
        set: |c, _, v| c.turbine.bsr_opt = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (0.5, 0.85),
        min_points: 2,
        informed_by: &["after_turbine_temperature_change_K"],
        ..BASE
    },
    Free {
        key: "turbine.bypass_area_m2",
        applies: |s| s.turbine.bypass_opens_at < 1.0,
        get: |s| s.turbine.bypass_area,
        set: |c, _, v| c.turbine.bypass_area_m2 = Some(v),
        // from shut: an area of the order of a twentieth of a large engine's turbine's
        scale: Scale::Absolute(0.005),
        bounds: (0.0, 0.5),
        // its flow shows against the turbine's only with points below and above its opening
        min_points: 2,
        informed_by: &[
            "exhaust_receiver_pressure_bar",
            "after_turbine_temperature_K",
        ],
        ..BASE
    },
    Free {
        key: "cylinder.compression_ratio",
        get: |s| s.cylinder.compression_ratio,
        set: |c, _, v| c.cylinder.compression_ratio = Some(v),
        scale: Scale::Relative(0.05),
        bounds: (12.0, 26.0),
        // p_comp is the scavenge pressure times the compression's rise: without a measured
        // scavenge pressure it tells the ratio from the air no more than their product
        requires: &["scavenge_pressure_bar"],
        informed_by: &["p_comp_bar"],
        ..BASE
    },
    Free {
        key: "cylinder.woschni_scale",
        get: |s| s.cylinder.woschni_scale,
        set: |c, _, v| c.cylinder.woschni_scale = Some(v),
        scale: Scale::Relative(0.1),
        // zero-dimensional models of large low-speed two-strokes scale Woschni by 0.5-1; the
        // fit may go a little under, not to a cylinder without wall heat
        bounds: (0.3, 3.0),
        informed_by: &[RACK_AGREEMENT],
        ..BASE
    },
    Free {
        key: "cylinder.vit_soi_deg",
        get: vit_mean,
        set: |c, s, v| {
            let shift = v - vit_mean(s);
            c.cylinder.vit_soi_deg = Some(s.cylinder.vit_soi.map(|x| x / DEG + shift));
        },
        scale: Scale::Absolute(1.0),
        bounds: (-12.0, 8.0),
        informed_by: &["p_max_bar"],
        ..BASE
    },
];

/// The free constant with the calibration file key `key`.
pub fn by_key(key: &str) -> Option<&'static Free> {
    ALL.iter().find(|f| f.key == key)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every entry names its own constant, its informing quantities and bounds that hold the
    /// default engine's value, and reads back what it writes: none fell back on the base's
    /// placeholders.
    #[test]
    fn every_free_constant_has_its_own_key_quantities_and_bounds() {
        let s = EngineSpec::default();
        for (i, f) in ALL.iter().enumerate() {
            assert!(!f.key.is_empty(), "entry {i}");
            assert!(
                ALL.iter().filter(|g| g.key == f.key).count() == 1,
                "{}",
                f.key
            );
            assert!(!f.informed_by.is_empty(), "{}", f.key);
            let (lo, hi) = f.bounds;
            let v = (f.get)(&s);
            assert!(
                lo < hi && (lo..=hi).contains(&v),
                "{}: {v} in {lo}..{hi}",
                f.key
            );
            // what `set` writes, the spec reads back through `get`
            let w = 0.5 * (v + if v < hi { hi } else { lo });
            let mut c = Calibration::default();
            (f.set)(&mut c, &s, w);
            let mut t = s.clone();
            c.apply(&mut t);
            let back = (f.get)(&t);
            assert!(
                (back - w).abs() <= 1e-9 * w.abs().max(1.0),
                "{}: {back} for {w}",
                f.key
            );
        }
    }
}
