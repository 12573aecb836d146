//! `dotted.key=value` overrides (the command line's `--set`).
//!
//! The value is parsed as a TOML value (`3.99`, `true`, `"cos2"`, `[1, 2]`); a bare
//! word that is not valid TOML is taken as a string, so `cam.shape=cos2` works.

use super::schema;
use crate::error::{Error, Result};

/// Parses the value half of an override.
pub fn parse_value(raw: &str) -> toml::Value {
    let raw = raw.trim();
    match toml::from_str::<toml::Table>(&format!("v = {raw}")) {
        Ok(mut t) => t
            .remove("v")
            .unwrap_or_else(|| toml::Value::String(raw.into())),
        Err(_) => toml::Value::String(raw.to_string()),
    }
}

/// The dotted key of a `dotted.key=value` override (trimmed), if it has an `=`.
pub fn key(assignment: &str) -> Option<&str> {
    assignment.split_once('=').map(|(k, _)| k.trim())
}

/// Applies one `dotted.key=value` override to a drive table.
///
/// The key must be one of [`schema::KEYS`]; an unknown key is an error that lists the
/// keys of its section.
pub fn apply(table: &mut toml::Table, assignment: &str) -> Result<()> {
    let fail = |reason: String| Error::Override {
        assignment: assignment.to_string(),
        reason,
    };
    let (key, raw) = assignment
        .split_once('=')
        .ok_or_else(|| fail("expected `dotted.key=value`".into()))?;
    set(table, key.trim(), parse_value(raw)).map_err(fail)
}

/// Sets the dotted `key` of a drive table to `value`. The key must be one of
/// [`schema::KEYS`]; the error (an unknown key, with the keys of its section) is the
/// reason alone, for the caller to frame.
pub(crate) fn set(
    table: &mut toml::Table,
    key: &str,
    value: toml::Value,
) -> std::result::Result<(), String> {
    if schema::find(key).is_none() {
        let hint = schema::unknown_key_hint(key);
        return Err(format!("unknown key `{key}`; {hint}"));
    }
    let mut parts: Vec<&str> = key.split('.').collect();
    let leaf = parts.pop().unwrap_or(key);
    let mut cur = &mut *table;
    for p in parts {
        let entry = cur
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        cur = match entry {
            toml::Value::Table(t) => t,
            _ => return Err(format!("`{p}` in the drive is not a table")),
        };
    }
    cur.insert(leaf.to_string(), value);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_parse_as_toml_with_bare_words_as_strings() {
        assert_eq!(parse_value("3.99"), toml::Value::Float(3.99));
        assert_eq!(parse_value("196"), toml::Value::Integer(196));
        assert_eq!(parse_value("cos2"), toml::Value::String("cos2".into()));
        assert_eq!(parse_value("\"cup\""), toml::Value::String("cup".into()));
        assert!(parse_value("nan").as_float().is_some_and(f64::is_nan));
    }

    #[test]
    fn the_key_of_an_override_is_trimmed() {
        assert_eq!(
            key(" mesh.friction_coefficient =0.05"),
            Some("mesh.friction_coefficient")
        );
        assert_eq!(key("no-equals"), None);
    }

    #[test]
    fn unknown_key_lists_the_section() {
        let mut t = toml::Table::new();
        let e = apply(&mut t, "gears.shift_circ=3.99").unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("gears.shift_circ"), "{msg}");
        assert!(msg.contains("gears.shift_circular"), "{msg}");
        assert!(apply(&mut t, "gears.shift_circular").is_err());
    }

    #[test]
    fn sets_nested_keys() {
        let mut t = toml::Table::new();
        apply(&mut t, "gears.shift_circular=3.99").unwrap();
        assert_eq!(
            schema::lookup(&t, "gears.shift_circular"),
            Some(&toml::Value::Float(3.99))
        );
    }
}
