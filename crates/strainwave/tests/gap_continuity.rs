//! Continuity of the searched contact gap (docs/loaded.md, "Open"). Slow (a minute in
//! release): `cargo test --release -p strainwave --test gap_continuity -- --ignored
//! --nocapture` prints every step it finds.

use strainwave::geometry::DriveGeometry;
use strainwave::mesh::field::DisplacementField;
use strainwave::mesh::gap::{Flank, MeshSetup};
use strainwave::mesh::pose::ToothPose;

/// A step: a change of the gap beyond its neighbours' change (a jump, not a slope), m.
const REPORTED: f64 = 0.02e-6;

/// For every tooth and flank of paper-1 in the loaded state at ψ = 1.5°, 800 N·m, at
/// five axial stations, the gap of `MeshSetup::contact_gap` as the tooth's radial
/// displacement w (then its tangential displacement v) is shifted over ±2 µm in
/// 0.01 µm steps. Measured: 1 076 sections near contact; the gap jumps at 6 of them,
/// by 0.022–0.038 µm (each jump shows as a pair of opposite bends), about 10 µm out of
/// contact. The check is that no step reaches 0.1 µm.
#[test]
#[ignore]
fn the_contact_gap_steps_by_less_than_0_1_um() -> Result<(), strainwave::Error> {
    let d = strainwave::presets::find("paper-1")?.load(&[])?.drive;
    let geometry = DriveGeometry::new(&d);
    let model = strainwave::analysis::loaded::LoadedModel::new(&d)?;
    let psi = 1.5f64.to_radians();
    let state = model.solve(psi, 800.0, None)?;
    let field = model.deformation(&state)?;
    let setup = MeshSetup {
        geometry: &geometry,
        flexspline_turn: strainwave::kinematics::flexspline_turn(&d, psi),
        windup: state.rim_windup,
        psi,
        samples: d.numerics.flank_samples.max(2) as usize,
        sample_table: None,
    };
    let (h, steps) = (1e-8, 400);
    let (mut sections, mut jumps, mut largest) = (0, 0, 0.0f64);
    for k in 0..geometry.flexspline.z as usize {
        let (center, from_major) = setup.tooth_angles(k);
        for (z, along) in [0.0, 7.5e-3, 15e-3, 22.5e-3, 30e-3]
            .into_iter()
            .flat_map(|z| [(z, 0), (z, 1)])
        {
            let base = field.at(from_major, z);
            for flank in Flank::BOTH {
                let g: Vec<f64> = (0..=steps)
                    .map(|i| {
                        let mut m = base;
                        let t = (i as f64 - steps as f64 / 2.0) * h;
                        if along == 0 {
                            m.w += t
                        } else {
                            m.v += t
                        }
                        setup.contact_gap(&ToothPose::new(center, geometry.mid_radius, &m), flank)
                    })
                    .collect();
                if g.iter().all(|x| *x > 20e-6) {
                    continue; // well out of mesh
                }
                sections += 1;
                for i in 1..steps {
                    let bend = (g[i + 1] - g[i]) - (g[i] - g[i - 1]);
                    largest = largest.max(bend.abs());
                    if bend.abs() > REPORTED {
                        jumps += 1;
                        println!(
                            "tooth {k:3} ({:7.2}°) {:8} z {:4.1} mm: at {}{:+.2} µm the gap {:.4} µm steps by {:+.4} µm",
                            from_major.to_degrees(),
                            flank.name(),
                            z * 1e3,
                            if along == 0 { "w" } else { "v" },
                            (i as f64 - steps as f64 / 2.0) * h * 1e6,
                            g[i] * 1e6,
                            bend * 1e6
                        );
                    }
                }
            }
        }
    }
    println!(
        "{jumps} steps above {} µm in {sections} sections near contact; the largest {:.3} µm",
        REPORTED * 1e6,
        largest * 1e6
    );
    assert!(sections > 500, "{sections} sections near contact");
    assert!(largest < 0.1e-6, "a step of {:.3} µm", largest * 1e6);
    Ok(())
}
