//! Kinematics of a two-wave drive (docs/model.md §1).
//!
//! The cam turns at ω_h. With the circular spline fixed the flexspline is the output,
//! ω_g = −ω_h (Z_b − Z_g)/Z_g and U = ω_h/ω_g = −Z_g/(Z_b − Z_g); with the flexspline
//! fixed the circular spline is the output and U = Z_b/(Z_b − Z_g).
//!
//! The geometry is always set up in the circular spline's frame: for a generator angle
//! ψ (measured from the circular spline), the flexspline has turned by
//! −ψ (Z_b − Z_g)/Z_g relative to it, whichever member is fixed.

use crate::drive::{DriveSpec, FixedMember};

/// Gear ratio U = ω_h / ω_out (signed).
pub fn gear_ratio(drive: &DriveSpec) -> f64 {
    let zg = drive.gears.teeth_flexspline as f64;
    let zb = drive.gears.teeth_circular as f64;
    match drive.kinematics.fixed {
        FixedMember::Circular => -zg / (zb - zg),
        FixedMember::Flexspline => zb / (zb - zg),
    }
}

/// Rotation of the flexspline relative to the circular spline when the generator has
/// turned by `psi` relative to the circular spline: −ψ (Z_b − Z_g)/Z_g.
pub fn flexspline_turn(drive: &DriveSpec, psi: f64) -> f64 {
    let zg = drive.gears.teeth_flexspline as f64;
    let zb = drive.gears.teeth_circular as f64;
    -psi * (zb - zg) / zg
}

/// Angular speed of the flexspline over that of the cam, in the fixed frame:
/// 1/U with the circular spline fixed, 0 with the flexspline fixed.
pub fn flexspline_speed_ratio(drive: &DriveSpec) -> f64 {
    match drive.kinematics.fixed {
        FixedMember::Circular => 1.0 / gear_ratio(drive),
        FixedMember::Flexspline => 0.0,
    }
}

/// Turn of the cage relative to the cam when the cam has turned by `psi` (rolling
/// without slip): the cage runs at the mean of the races' speeds weighted by their
/// radii, ω_c = (ω_h R_i + ω_g R_o)/(R_i + R_o), so relative to the cam it turns by
/// ψ (ω_g/ω_h − 1) R_o/(R_i + R_o).
pub fn cage_turn(
    drive: &DriveSpec,
    psi: f64,
    inner_race_radius: f64,
    outer_race_radius: f64,
) -> f64 {
    psi * (flexspline_speed_ratio(drive) - 1.0) * outer_race_radius
        / (inner_race_radius + outer_race_radius)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_drive_1_ratios() {
        let mut d = DriveSpec::default();
        assert_eq!(gear_ratio(&d), -98.0);
        d.kinematics.fixed = FixedMember::Flexspline;
        assert_eq!(gear_ratio(&d), 99.0);
    }

    #[test]
    fn cage_runs_at_the_radius_weighted_mean_of_the_races() {
        // Flexspline fixed: the outer race stands still, so relative to the cam the
        // cage goes back by R_o/(R_i + R_o) of the cam's turn (the classical
        // epicyclic result for rolling without slip).
        let mut d = DriveSpec::default();
        d.kinematics.fixed = FixedMember::Flexspline;
        let (ri, ro) = (63e-3, 75e-3);
        assert!((cage_turn(&d, 1.0, ri, ro) + ro / (ri + ro)).abs() < 1e-15);
        // Circular spline fixed: the outer race turns at ω_h/U, and the inertial cage
        // speed is (R_i + R_o/U)/(R_i + R_o).
        d.kinematics.fixed = FixedMember::Circular;
        let u = gear_ratio(&d);
        let inertial = cage_turn(&d, 1.0, ri, ro) + 1.0;
        assert!((inertial - (ri + ro / u) / (ri + ro)).abs() < 1e-15);
    }

    #[test]
    fn one_cam_turn_moves_the_flexspline_two_teeth() {
        let d = DriveSpec::default();
        let pitch = std::f64::consts::TAU / 196.0;
        let turn = flexspline_turn(&d, std::f64::consts::TAU);
        assert!((turn + 2.0 * pitch).abs() < 1e-14);
    }
}
