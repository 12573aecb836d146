//! Exact involute geometry of one gear with profile shift (docs/model.md §3): an external
//! flexspline or an internal circular spline, both cut by the basic rack
//! (α, h_a*, c*, ρ_f*). No rack approximation: the thickness at any radius follows
//! from the involute function.

use super::involute::{inv, inv_at};

/// External (flexspline) or internal (circular spline) teeth.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Teeth {
    /// Teeth point outwards.
    External,
    /// Teeth point inwards.
    Internal,
}

/// Basic rack of the cutting tool, dimensionless coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasicRack {
    /// Pressure angle α, rad.
    pub alpha: f64,
    /// Addendum coefficient h_a*.
    pub addendum: f64,
    /// Clearance coefficient c*.
    pub clearance: f64,
    /// Root fillet coefficient ρ_f*.
    pub fillet: f64,
}

/// One gear. Lengths in metres, angles in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gear {
    /// External or internal.
    pub teeth: Teeth,
    /// Number of teeth z.
    pub z: u32,
    /// Module m.
    pub module: f64,
    /// Profile shift coefficient x.
    pub shift: f64,
    /// Basic rack.
    pub rack: BasicRack,
    /// Pitch (reference) radius r = m z / 2.
    pub pitch_radius: f64,
    /// Base radius r_b = r cos α.
    pub base_radius: f64,
    /// Tip radius r_a.
    pub tip_radius: f64,
    /// Root radius r_f.
    pub root_radius: f64,
    /// Radius where the involute meets the root fillet (form radius): the lower end
    /// of the flank of an external gear, the outer end of an internal one.
    pub form_radius: f64,
    /// L of the form point along the base tangent; negative means undercut.
    pub form_base_tangent: f64,
}

impl Gear {
    /// Builds the gear. `tip_radius` overrides the standard tip
    /// r ± m(h_a* ± x). The result is not checked; see [`crate::drive`] validation.
    pub fn new(
        teeth: Teeth,
        z: u32,
        module: f64,
        shift: f64,
        rack: BasicRack,
        tip_radius: Option<f64>,
    ) -> Self {
        let r = module * z as f64 / 2.0;
        let rb = r * rack.alpha.cos();
        let sa = rack.alpha.sin();
        // Depth of the end of the rack's straight flank beyond the rolling line,
        // towards the gear body (inwards for external, outwards for internal).
        let straight = (rack.addendum + rack.clearance - rack.fillet * (1.0 - sa)) * module;
        let (tip, root, l_form) = match teeth {
            Teeth::External => (
                r + module * (rack.addendum + shift),
                r - module * (rack.addendum + rack.clearance - shift),
                r * sa - (straight - shift * module) / sa,
            ),
            Teeth::Internal => (
                r - module * (rack.addendum - shift),
                r + module * (rack.addendum + rack.clearance + shift),
                r * sa + (straight + shift * module) / sa,
            ),
        };
        let form = (rb * rb + l_form.max(0.0).powi(2)).sqrt();
        Gear {
            teeth,
            z,
            module,
            shift,
            rack,
            pitch_radius: r,
            base_radius: rb,
            tip_radius: tip_radius.unwrap_or(tip),
            root_radius: root,
            form_radius: form,
            form_base_tangent: l_form,
        }
    }

    /// Angular pitch 2π/z.
    pub fn angular_pitch(&self) -> f64 {
        std::f64::consts::TAU / self.z as f64
    }

    /// Half angle of the involute-bounded body at the pitch circle: of the tooth for
    /// an external gear (s/2r, s = m(π/2 + 2x tan α)), of the space for an internal
    /// one (e/2r, e = m(π/2 + 2x tan α)).
    pub fn half_angle_at_pitch(&self) -> f64 {
        let w =
            self.module * (std::f64::consts::FRAC_PI_2 + 2.0 * self.shift * self.rack.alpha.tan());
        w / (2.0 * self.pitch_radius)
    }

    /// Half angle, at radius `r`, of the body bounded by the two involutes: the tooth
    /// of an external gear, the space of an internal one:
    /// θ(r) = θ_p + inv α − inv α_r.
    pub fn involute_half_angle(&self, r: f64) -> f64 {
        self.half_angle_at_pitch() + inv(self.rack.alpha) - inv_at(self.base_radius, r)
    }

    /// Arc tooth thickness at radius `r`.
    pub fn tooth_thickness(&self, r: f64) -> f64 {
        match self.teeth {
            Teeth::External => 2.0 * r * self.involute_half_angle(r),
            Teeth::Internal => r * self.angular_pitch() - 2.0 * r * self.involute_half_angle(r),
        }
    }

    /// Arc space width at radius `r`.
    pub fn space_width(&self, r: f64) -> f64 {
        r * self.angular_pitch() - self.tooth_thickness(r)
    }

    /// Tooth thickness at the tip circle (the tip land).
    pub fn tip_land(&self) -> f64 {
        self.tooth_thickness(self.tip_radius)
    }

    /// Radial extent of the involute flank: (inner, outer) radius.
    pub fn flank_range(&self) -> (f64, f64) {
        match self.teeth {
            Teeth::External => (self.form_radius.max(self.base_radius), self.tip_radius),
            Teeth::Internal => (self.tip_radius, self.form_radius),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn rack() -> BasicRack {
        BasicRack {
            alpha: 20f64.to_radians(),
            addendum: 1.0,
            clearance: 0.25,
            fillet: 0.38,
        }
    }

    #[test]
    fn unshifted_tooth_is_half_the_pitch_at_the_pitch_circle() {
        for teeth in [Teeth::External, Teeth::Internal] {
            let g = Gear::new(teeth, 40, 2e-3, 0.0, rack(), None);
            assert!((g.tooth_thickness(g.pitch_radius) - PI * 2e-3 / 2.0).abs() < 1e-15);
            assert!((g.space_width(g.pitch_radius) - PI * 2e-3 / 2.0).abs() < 1e-15);
        }
    }

    #[test]
    fn shifted_thickness_at_pitch_is_the_rack_formula() {
        // External: s = m(π/2 + 2x tan α); internal: e = m(π/2 + 2x tan α).
        let m = 0.8e-3;
        let x = 4.07;
        let s = m * (PI / 2.0 + 2.0 * x * 20f64.to_radians().tan());
        let g = Gear::new(Teeth::External, 196, m, x, rack(), None);
        assert!((g.tooth_thickness(g.pitch_radius) - s).abs() < 1e-15);
        let c = Gear::new(Teeth::Internal, 198, m, x, rack(), None);
        assert!((c.space_width(c.pitch_radius) - s).abs() < 1e-15);
    }

    #[test]
    fn base_circle_thickness_is_independent_of_radius_form() {
        // s_b = r_b (s/r + 2 inv α): the classical base-circle thickness.
        let g = Gear::new(Teeth::External, 30, 3e-3, 0.3, rack(), None);
        let a = rack().alpha;
        let s = g.tooth_thickness(g.pitch_radius);
        let sb = g.base_radius * (s / g.pitch_radius + 2.0 * inv(a));
        assert!((g.tooth_thickness(g.base_radius) - sb).abs() < 1e-14);
    }

    #[test]
    fn tip_thickness_against_a_hand_computation() {
        // Independent computation (a few lines of Python with math.tan/acos) for paper
        // drive 1 (m = 0.8, z = 196, x = 4.07): r = 78.4, r_b = 78.4 cos 20° = 73.67190,
        // r_a = 82.456, s = m(π/2 + 2x tan α) = 3.62686,
        // s_a = 2 r_a (s/2r + inv α − inv α_a) = 0.188816 mm.
        let g = Gear::new(Teeth::External, 196, 0.8e-3, 4.07, rack(), None);
        assert!((g.tip_radius - 82.456e-3).abs() < 1e-12);
        assert!((g.base_radius - 73.671_901e-3).abs() < 1e-9);
        assert!(
            (g.tip_land() * 1e3 - 0.188_816).abs() < 1e-6,
            "{}",
            g.tip_land() * 1e3
        );
    }

    #[test]
    fn external_and_internal_diameters() {
        let m = 0.8e-3;
        let fs = Gear::new(Teeth::External, 196, m, 4.07, rack(), None);
        let cs = Gear::new(Teeth::Internal, 198, m, 3.95, rack(), None);
        // d_f = d − 2m(h_a* + c* − x), d_a(internal) = d − 2m(h_a* − x),
        // d_f(internal) = d + 2m(h_a* + c* + x).
        assert!((2.0 * fs.root_radius - (156.8e-3 - 2.0 * m * (1.25 - 4.07))).abs() < 1e-12);
        assert!((2.0 * cs.tip_radius - (158.4e-3 - 2.0 * m * (1.0 - 3.95))).abs() < 1e-12);
        assert!((2.0 * cs.root_radius - (158.4e-3 + 2.0 * m * (1.25 + 3.95))).abs() < 1e-12);
        // Internal: tooth thickness grows outwards, external: it shrinks.
        assert!(cs.tooth_thickness(cs.tip_radius) < cs.tooth_thickness(cs.form_radius));
        assert!(fs.tooth_thickness(fs.form_radius) > fs.tip_land());
    }

    #[test]
    fn internal_space_equals_external_tooth_of_the_same_rack_position() {
        // An internal gear's space is the external tooth of a gear with the same z,
        // shift and rack: same involutes, same half angle at every radius.
        let e = Gear::new(Teeth::External, 100, 1e-3, 0.5, rack(), None);
        let i = Gear::new(Teeth::Internal, 100, 1e-3, 0.5, rack(), None);
        for r in [49e-3, 50e-3, 51e-3] {
            assert!((e.tooth_thickness(r) - i.space_width(r)).abs() < 1e-15);
        }
    }

    #[test]
    fn undercut_appears_below_the_classical_limit() {
        // Exact rack with fillet: undercut when x < h_a* + c* − ρ_f*(1 − sin α) − z sin²α/2.
        let r = rack();
        let z = 12u32;
        let lim = r.addendum + r.clearance
            - r.fillet * (1.0 - r.alpha.sin())
            - z as f64 * r.alpha.sin().powi(2) / 2.0;
        let ok = Gear::new(Teeth::External, z, 1e-3, lim + 0.01, r, None);
        let cut = Gear::new(Teeth::External, z, 1e-3, lim - 0.01, r, None);
        assert!(ok.form_base_tangent > 0.0);
        assert!(cut.form_base_tangent < 0.0);
    }
}
