//! Displacement fields of the flexspline mid-surface, as the mesh sees them.
//!
//! The pose and gap functions take any [`DisplacementField`]: the plane ring mode
//! here, and the shell of a later model, whose displacements vary along the axis.

use crate::cam::CamProfile;

/// Displacement of the mid-surface at one point, metres and radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MidSurface {
    /// Radial displacement w (outwards).
    pub w: f64,
    /// Tangential displacement v (towards +φ).
    pub v: f64,
    /// Axial displacement u (towards +z, away from the open end).
    pub u: f64,
    /// Rotation of the section normal (the tooth axis) about the axis,
    /// counter-clockwise: γ = (v − ∂w/∂φ)/r.
    pub rotation: f64,
}

/// A displacement field of the flexspline mid-surface in the generator's frame:
/// `phi` is the material angle from the major axis, `z` the axial coordinate from the
/// open end (metres).
pub trait DisplacementField {
    /// The displacement at (φ, z).
    fn at(&self, phi: f64, z: f64) -> MidSurface;

    /// ∂/∂φ of the displacement at (φ, z); by central differences unless a field
    /// knows it in closed form.
    fn slope(&self, phi: f64, z: f64) -> MidSurface {
        let h = 1e-6;
        let (a, b) = (self.at(phi + h, z), self.at(phi - h, z));
        MidSurface {
            w: (a.w - b.w) / (2.0 * h),
            v: (a.v - b.v) / (2.0 * h),
            u: (a.u - b.u) / (2.0 * h),
            rotation: (a.rotation - b.rotation) / (2.0 * h),
        }
    }
}

/// The plane ring mode: the mid-surface takes the cam-imposed shape w = w_0 f(φ) at
/// every axial station and stays inextensible, v = −w_0 ∫ f dφ, u = 0
/// (docs/model.md §4, "a plane ring mode stays available as the special case").
#[derive(Debug, Clone, PartialEq)]
pub struct RingField {
    /// Normalised cam profile f.
    pub profile: CamProfile,
    /// w_0, metres.
    pub w0: f64,
    /// Mid-surface radius, metres.
    pub radius: f64,
}

impl DisplacementField for RingField {
    fn at(&self, phi: f64, _z: f64) -> MidSurface {
        let w = self.w0 * self.profile.value(phi);
        let v = self.w0 * self.profile.tangential(phi);
        let dw = self.w0 * self.profile.derivative(phi);
        MidSurface {
            w,
            v,
            u: 0.0,
            rotation: (v - dw) / self.radius,
        }
    }
}
