//! The flexspline (docs/model.md §4): by default a general thin shell of revolution
//! ([`revolution`]: Sanders–Koiter, Fourier harmonics, elements along the meridian);
//! for comparison the semi-momentless (Vlasov) cylindrical shell, whose theory this
//! module's own items implement (below), and the plane ring.
//!
//! # Coordinates and signs
//!
//! Mid-surface radius R; z along the axis from the open end (z = 0) to the diaphragm
//! (z = L); φ the circumferential angle, with (e_r, e_φ, e_z) right-handed
//! (e_r × e_φ = e_z). Displacements of the mid-surface: w radial, **positive
//! outwards** (as in [`crate::ring`]); v circumferential, positive along e_φ
//! (increasing φ); u axial, positive along e_z (towards the diaphragm). θ is the
//! rotation of the normal about e_z (right-hand rule), θ = (v − ∂w/∂φ)/R: a rigid turn
//! v = Rα gives θ = α. Loads per unit mid-surface area: p_r along e_r (outwards),
//! p_φ along e_φ, and a distributed moment m_z about e_z, positive with θ.
//!
//! # Semi-momentless (Vlasov) theory
//!
//! Linear strains of the mid-surface: ε_z = ∂u/∂z, ε_φ = (∂v/∂φ + w)/R,
//! γ = ∂v/∂z + ∂u/(R ∂φ), and the change of hoop curvature
//! κ_φ = (1/R) ∂θ/∂φ = (∂v/∂φ − ∂²w/∂φ²)/R² (positive = more curved). The theory
//! neglects the axial and twisting moments (M_z = M_zφ = 0) and takes the mid-surface
//! as circumferentially inextensible and unsheared, ε_φ = 0 and γ = 0; N_φ and N_zφ
//! are then reactions that do no work. The strain energy per unit area is
//! ½ A ε_z² + ½ D κ_φ² with
//!
//! - A = E h, the axial membrane stiffness. Not E h/(1 − ν²): in this theory N_φ is
//!   fixed by the radial equilibrium of the hoop and is of the order of the hoop
//!   bending terms, far below ν N_z (for the paper's flexspline N_φ/N_z ~ 10⁻³), so
//!   the axial membrane state is uniaxial and N_z = E h ε_z; the hoop strain
//!   −ν ε_z that goes with it is negligible in the kinematics (R ν ε_z ≪ w).
//!   E h/(1 − ν²) would be a hoop held at ε_φ ≡ 0 by a force N_φ = ν N_z, which the
//!   theory does not have. The difference is 1 − ν² ≈ 0.91 on the axial stiffness
//!   (2.3 % on β). The segments take A and D as numbers ([`harmonic::ShellSegment`]),
//!   so a toothed rim or another rule is the caller's choice;
//!   [`harmonic::ShellSegment::isotropic`] applies A = E h, D = E h³/(12(1 − ν²)).
//! - D = E h³/(12(1 − ν²)), the hoop bending stiffness.
//!
//! # One harmonic n ≥ 2 ([`harmonic`])
//!
//! Cosine family: w = W(z) cos nφ, v = V(z) sin nφ, u = U(z) cos nφ. Then
//!
//! ```text
//!   ε_φ = 0  ⇒  (nV + W)/R = 0           ⇒  V = −W/n,
//!   γ = 0    ⇒  V' − nU/R = 0            ⇒  U = R V'/n = −R W'/n²,
//!   ε_z = U' = −R W''/n²,                    N_z = −A R W''/n² · cos nφ,
//!   κ_φ = (nV + n²W)/R² = (n² − 1) W/R² · cos nφ,
//!   θ   = (V + nW)/R   = (n² − 1) W/(nR) · sin nφ.
//! ```
//!
//! With ∫cos² nφ R dφ = πR, the energy per unit length of axis is
//! (πR/2) [ (A R²/n⁴) W''² + (D (n² − 1)²/R⁴) W² ], and loads p_r = p_w cos nφ,
//! p_φ = p_v sin nφ, m_z = m sin nφ do the work (per unit length)
//! πR W [p_w − p_v/n + m (n² − 1)/(nR)] on it: the radial load on w, the tangential
//! one on v = −(W/n) sin nφ, the moment on θ. Stationarity (dividing by πR) is a beam
//! on an elastic foundation,
//!
//! ```text
//!   (A R²/n⁴ · W'')'' + D (n² − 1)²/R⁴ · W = q_n,   q_n = p_w − p_v/n + m (n² − 1)/(nR),
//! ```
//!
//! with the natural end terms [EI W''] δW' and [(EI W'')'] δW. So EI W'' ∝ −N_z
//! ("bending moment" = axial membrane force) and (EI W'')' ∝ N_z' ∝ N_zφ ("shear" =
//! the in-plane shear flow, from the axial equilibrium ∂N_z/∂z + ∂N_zφ/(R∂φ) = 0).
//!
//! Sine family: w = W sin nφ, v = (W/n) cos nφ, u = U sin nφ, θ = −(n² − 1) W/(nR) cos nφ
//! (the cosine family turned by π/(2n)); the same equation holds with
//! p_r = p_w sin nφ, p_φ = −p_v cos nφ, m_z = −m cos nφ.
//! [`harmonic::point_force_load`] gives both families' loads of a concentrated force.
//!
//! Boundary conditions: the open end (z = 0) is free, N_z = 0 and N_zφ = 0, i.e.
//! W'' = W''' = 0 (natural). A cup's diaphragm (z = L) keeps the section round,
//! w = v = 0 ⇒ W = 0, and leaves u free, N_z = 0 ⇒ W'' = 0 (natural): a simple
//! support. A pipe is free at both ends. With no axial variation the harmonic is the
//! inextensible ring, W = q R⁴/(D (n² − 1)²) ([`harmonic::ring_deflection`]).
//!
//! The decay rate β = (k/(4 EI))^{1/4} grows like n²: for a steel flexspline of
//! R = 80 mm, h = 1.5 mm it is about 2.3 /m at n = 2 (the cup cones almost linearly)
//! and 24 /m at n = 6; the mesh must resolve 1/β of the highest harmonic used.
//!
//! # Discretisation ([`hermite`])
//!
//! Cubic Hermite elements (W, W' per node) on each segment, consistent foundation
//! and load matrices, a banded Cholesky factorisation done once per harmonic.
//!
//! # n = 0, n = 1, torsion ([`axisymmetric`])
//!
//! Axisymmetric bending with a membrane hoop; the tube as an Euler beam; the torsion
//! of a thin tube.

pub mod axisymmetric;
pub mod band;
pub mod harmonic;
pub mod hermite;
pub mod parity;
pub mod patch;
pub mod response;
pub mod revolution;
pub mod series;
