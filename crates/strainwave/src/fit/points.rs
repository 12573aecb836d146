//! The measured-points file of a fit: CSV text with a header line.
//!
//! ```text
//! # test rig, drive 1, 20 °C            ← lines starting with # are comments
//! output_torque_nm,eta_generator,eta_mesh,weight
//! 200,0.962,0.941,1
//! 800,0.975,,2                          ← an empty cell: not measured there
//! ```
//!
//! Columns, in any order (names are matched exactly, after trimming spaces):
//! - `output_torque_nm` (required): the output torque M_c of the point, N·m, ≥ 0;
//! - `eta_generator`, `eta_mesh`, `eta_total` (at least one): the measured η_H,
//!   η_mesh and η = η_H·η_mesh, as fractions in [0, 1] (not per cent); an empty
//!   cell means "not measured at this point", and every row needs one value;
//! - `weight` (optional, default 1): w ≥ 0 of every value of the row in the cost
//!   ½ Σ w (model − measured)²; an empty cell is 1.
//!
//! Any other column is refused (a misspelt `eta_mesh` would otherwise be ignored
//! silently). Cells are separated by commas and trimmed; quoting is not supported
//! (every cell is a number or a column name). Every error names the 1-based line of
//! the text and the column.

use crate::error::{Error, Result};

/// A measured quantity: a column of the points file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// η_H, the wave generator's efficiency (eq. 5), column `eta_generator`.
    EtaGenerator,
    /// η_mesh, the mesh efficiency (eqs. 7–9), column `eta_mesh`.
    EtaMesh,
    /// η = η_H·η_mesh, column `eta_total`.
    EtaTotal,
}

impl Quantity {
    /// All quantities, in column order.
    pub const ALL: [Quantity; 3] = [
        Quantity::EtaGenerator,
        Quantity::EtaMesh,
        Quantity::EtaTotal,
    ];

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::EtaGenerator => "eta_generator",
            Quantity::EtaMesh => "eta_mesh",
            Quantity::EtaTotal => "eta_total",
        }
    }

    /// The model's value of the quantity from (η_H, η_mesh).
    pub fn of(self, eta_generator: f64, eta_mesh: f64) -> f64 {
        match self {
            Quantity::EtaGenerator => eta_generator,
            Quantity::EtaMesh => eta_mesh,
            Quantity::EtaTotal => eta_generator * eta_mesh,
        }
    }
}

/// The torque column.
pub const TORQUE_COLUMN: &str = "output_torque_nm";
/// The weight column.
pub const WEIGHT_COLUMN: &str = "weight";

/// One measured value: a cell of a measured column.
#[derive(Debug, Clone, PartialEq)]
pub struct Measurement {
    /// 1-based line of the points text.
    pub line: usize,
    /// Output torque M_c, N·m.
    pub torque: f64,
    /// What was measured.
    pub quantity: Quantity,
    /// The measured value.
    pub value: f64,
    /// Its weight w ≥ 0.
    pub weight: f64,
}

/// A parsed points file.
#[derive(Debug, Clone, PartialEq)]
pub struct Points {
    /// The measured columns present, in [`Quantity::ALL`] order.
    pub quantities: Vec<Quantity>,
    /// Every measured value, row by row, in column order within a row.
    pub measurements: Vec<Measurement>,
}

impl Points {
    /// The distinct torques, ascending.
    pub fn torques(&self) -> Vec<f64> {
        let mut t: Vec<f64> = self.measurements.iter().map(|m| m.torque).collect();
        t.sort_by(f64::total_cmp);
        t.dedup();
        t
    }
}

fn at(line: usize, reason: String) -> Error {
    Error::Points {
        line: Some(line),
        reason,
    }
}

/// A cell as a finite number.
fn number(line: usize, column: &str, cell: &str) -> Result<f64> {
    let v: f64 = cell.parse().map_err(|_| {
        at(
            line,
            format!("`{column}` is `{cell}`, which is not a number"),
        )
    })?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(at(
            line,
            format!("`{column}` is `{cell}`, not a finite number"),
        ))
    }
}

/// Parses a points file (see the module documentation for the format).
pub fn parse(text: &str) -> Result<Points> {
    let mut header: Option<(usize, Vec<String>)> = None;
    let mut columns: Vec<Option<Quantity>> = Vec::new();
    let (mut torque_col, mut weight_col) = (None, None);
    let mut quantities = Vec::new();
    let mut measurements = Vec::new();
    let mut rows = 0usize;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let trimmed = raw.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        if trimmed.contains('"') {
            return Err(at(
                line,
                "quoted fields are not supported: the cells are plain numbers".into(),
            ));
        }
        let record: Vec<&str> = trimmed.split(',').map(str::trim).collect();
        let Some((header_line, names)) = &header else {
            let names: Vec<String> = record.iter().map(|s| s.to_string()).collect();
            for (i, name) in names.iter().enumerate() {
                if names[..i].contains(name) {
                    return Err(at(line, format!("the column `{name}` appears twice")));
                }
                let q = Quantity::ALL.into_iter().find(|q| q.name() == name);
                match (name.as_str(), q) {
                    (TORQUE_COLUMN, _) => torque_col = Some(i),
                    (WEIGHT_COLUMN, _) => weight_col = Some(i),
                    (_, Some(q)) => quantities.push(q),
                    _ => {
                        return Err(at(
                            line,
                            format!(
                                "unknown column `{name}`; the columns are {TORQUE_COLUMN} (required), eta_generator, eta_mesh, eta_total (at least one) and {WEIGHT_COLUMN} (optional)"
                            ),
                        ))
                    }
                }
                columns.push(q);
            }
            if torque_col.is_none() {
                return Err(at(
                    line,
                    format!("the header has no `{TORQUE_COLUMN}` column (the first line that is not a comment is the header)"),
                ));
            }
            if quantities.is_empty() {
                return Err(at(
                    line,
                    "the header has no measured column: give eta_generator, eta_mesh or eta_total"
                        .into(),
                ));
            }
            quantities.sort();
            header = Some((line, names));
            continue;
        };
        if record.len() != names.len() {
            return Err(at(
                line,
                format!(
                    "{} fields, but the header (line {header_line}) has {}",
                    record.len(),
                    names.len()
                ),
            ));
        }
        rows += 1;
        let cell = |i: usize| record.get(i).copied().unwrap_or("");
        let t_col = torque_col.unwrap_or(0);
        if cell(t_col).is_empty() {
            return Err(at(line, format!("`{TORQUE_COLUMN}` is empty")));
        }
        let torque = number(line, TORQUE_COLUMN, cell(t_col))?;
        if torque < 0.0 {
            return Err(at(
                line,
                format!("`{TORQUE_COLUMN}` is {torque}: the output torque must not be negative"),
            ));
        }
        let weight = match weight_col.map(cell) {
            None | Some("") => 1.0,
            Some(w) => number(line, WEIGHT_COLUMN, w)?,
        };
        if weight < 0.0 {
            return Err(at(
                line,
                format!("`{WEIGHT_COLUMN}` is {weight}: a weight must not be negative"),
            ));
        }
        let before = measurements.len();
        for (i, q) in columns.iter().enumerate() {
            let Some(q) = *q else { continue };
            if cell(i).is_empty() {
                continue;
            }
            let value = number(line, q.name(), cell(i))?;
            if !(0.0..=1.0).contains(&value) {
                return Err(at(
                    line,
                    format!(
                        "`{}` is {value}: an efficiency is a fraction in [0, 1] (not per cent)",
                        q.name()
                    ),
                ));
            }
            measurements.push(Measurement {
                line,
                torque,
                quantity: q,
                value,
                weight,
            });
        }
        if measurements.len() == before {
            return Err(at(
                line,
                "no measured value: every measured cell of the row is empty".into(),
            ));
        }
    }
    if header.is_none() {
        return Err(Error::Points {
            line: None,
            reason: format!("empty: no header line (e.g. `{TORQUE_COLUMN},eta_mesh`)"),
        });
    }
    if rows == 0 {
        return Err(Error::Points {
            line: None,
            reason: "no data rows after the header".into(),
        });
    }
    if measurements.iter().all(|m| m.weight == 0.0) {
        return Err(Error::Points {
            line: None,
            reason: "every weight is zero: nothing to fit".into(),
        });
    }
    Ok(Points {
        quantities,
        measurements,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse(text).unwrap_err().to_string()
    }

    #[test]
    fn reads_columns_in_any_order_with_comments_blank_cells_and_weights() {
        let p = parse(
            "# rig 3\n\n eta_mesh , output_torque_nm,weight, eta_generator\n0.94,200,,0.96\n# mid\n,800,2,0.97\n",
        )
        .unwrap();
        assert_eq!(p.quantities, [Quantity::EtaGenerator, Quantity::EtaMesh]);
        let got: Vec<_> = p
            .measurements
            .iter()
            .map(|m| (m.line, m.torque, m.quantity, m.value, m.weight))
            .collect();
        assert_eq!(
            got,
            [
                (4, 200.0, Quantity::EtaMesh, 0.94, 1.0),
                (4, 200.0, Quantity::EtaGenerator, 0.96, 1.0),
                (6, 800.0, Quantity::EtaGenerator, 0.97, 2.0),
            ]
        );
        assert_eq!(p.torques(), [200.0, 800.0]);
    }

    #[test]
    fn each_fault_names_its_line_and_column() {
        let h = "output_torque_nm,eta_mesh,weight\n";
        let cases = [
            (
                format!("{h}100,0.9,1\n200,0.9\n"),
                "line 3: 2 fields, but the header (line 1) has 3",
            ),
            (
                format!("{h}100,0.9x,1\n"),
                "line 2: `eta_mesh` is `0.9x`, which is not a number",
            ),
            (
                format!("{h}100,0.9,-1\n"),
                "line 2: `weight` is -1: a weight must not be negative",
            ),
            (format!("{h}-5,0.9,1\n"), "line 2: `output_torque_nm` is -5"),
            (
                format!("{h}100,91.5,1\n"),
                "line 2: `eta_mesh` is 91.5: an efficiency is a fraction",
            ),
            (format!("{h}100,,1\n"), "line 2: no measured value"),
            (
                format!("{h},0.9,1\n"),
                "line 2: `output_torque_nm` is empty",
            ),
            (
                format!("{h}inf,0.9,1\n"),
                "line 2: `output_torque_nm` is `inf`, not a finite number",
            ),
            (
                "eta_mesh\n0.9\n".into(),
                "line 1: the header has no `output_torque_nm` column",
            ),
            (
                "# x\noutput_torque_nm,weight\n1,1\n".into(),
                "line 2: the header has no measured column",
            ),
            (
                "output_torque_nm,eta_mseh\n1,0.9\n".into(),
                "line 1: unknown column `eta_mseh`",
            ),
            (
                "output_torque_nm,eta_mesh,eta_mesh\n".into(),
                "line 1: the column `eta_mesh` appears twice",
            ),
            ("# only\n".into(), "points file: empty"),
            (h.to_string(), "points file: no data rows"),
            (format!("{h}100,0.9,0\n"), "every weight is zero"),
        ];
        for (text, want) in cases {
            let got = err(&text);
            assert!(got.contains(want), "{text:?}: {got}");
        }
    }
}
