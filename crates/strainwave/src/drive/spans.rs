//! Between dotted keys and places in a drive file's text: which key a parser error's
//! byte span falls on (so that every refusal names its key), and where a key's value
//! stands (so that a report can point at it).
//!
//! Keys of array entries carry their index, `cam.fourier[1].n`; [`key_root`] drops it.

use std::ops::Range;

use toml_edit::{ImDocument, Item, TableLike};

/// `cam.fourier[0].n` → `cam.fourier`: the documented key an indexed key belongs to.
pub fn key_root(key: &str) -> &str {
    key.split('[').next().unwrap_or(key)
}

/// Byte span of a dotted key's value in TOML text, if the text gives it (an index in
/// the key is ignored: the span is the whole array's).
pub fn key_span(text: &str, key: &str) -> Option<Range<usize>> {
    let doc = ImDocument::parse(text.to_string()).ok()?;
    let mut item: &Item = doc.as_item();
    for part in key_root(key).split('.') {
        item = item.as_table_like()?.get(part)?;
    }
    item.span()
}

/// The deepest dotted key whose name or value covers byte `at` of TOML text:
/// `gears.module_mm` for an error on `module_mm = "x"`, `cam.fourier[1].n` inside
/// the second Fourier term, `gears` on the header `[gears]`. `None` if the text is
/// not TOML (a syntax error has no key, only a line) or `at` lies outside every key.
pub(crate) fn key_at(text: &str, at: usize) -> Option<String> {
    let doc = ImDocument::parse(text.to_string()).ok()?;
    let mut best = None;
    walk(doc.as_item(), at, "", &mut best);
    best
}

fn covers(span: Option<Range<usize>>, at: usize) -> bool {
    span.is_some_and(|s| s.start <= at && at < s.end.max(s.start + 1))
}

fn walk(item: &Item, at: usize, path: &str, best: &mut Option<String>) {
    let join = |leaf: &str| {
        if path.is_empty() {
            leaf.to_string()
        } else {
            format!("{path}.{leaf}")
        }
    };
    if let Some(t) = item.as_table_like() {
        walk_table(t, at, &join, best);
    } else if let Some(a) = item.as_array() {
        for (i, v) in a.iter().enumerate() {
            let p = format!("{path}[{i}]");
            if covers(v.span(), at) {
                *best = Some(p.clone());
            }
            walk(&Item::Value(v.clone()), at, &p, best);
        }
    } else if let Some(a) = item.as_array_of_tables() {
        for (i, t) in a.iter().enumerate() {
            let p = format!("{path}[{i}]");
            if covers(t.span(), at) {
                *best = Some(p.clone());
            }
            walk_table(t, at, &|leaf: &str| format!("{p}.{leaf}"), best);
        }
    }
}

fn walk_table(
    t: &dyn TableLike,
    at: usize,
    join: &dyn Fn(&str) -> String,
    best: &mut Option<String>,
) {
    for (k, v) in t.iter() {
        let p = join(k);
        let on_key = t
            .get_key_value(k)
            .is_some_and(|(key, _)| covers(key.span(), at));
        if on_key || covers(v.span(), at) {
            *best = Some(p.clone());
        }
        walk(v, at, &p, best);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "[gears]\nmodule_mm = 0.8\n\n[cam]\nshape = \"fourier\"\nfourier = [{ n = 2, cos = 1.0 }, { n = -1 }]\n\n[[cam.table]]\nangle_deg = 0\n";

    fn at(needle: &str) -> usize {
        TEXT.find(needle).expect("needle")
    }

    #[test]
    fn the_deepest_key_at_a_place() {
        assert_eq!(key_at(TEXT, at("0.8")).as_deref(), Some("gears.module_mm"));
        assert_eq!(
            key_at(TEXT, at("module_mm")).as_deref(),
            Some("gears.module_mm")
        );
        assert_eq!(key_at(TEXT, at("-1")).as_deref(), Some("cam.fourier[1].n"));
        assert_eq!(
            key_at(TEXT, at("cos")).as_deref(),
            Some("cam.fourier[0].cos")
        );
        assert_eq!(
            key_at(TEXT, at("angle_deg")).as_deref(),
            Some("cam.table[0].angle_deg")
        );
        assert_eq!(key_at(TEXT, at("gears")).as_deref(), Some("gears"));
        assert_eq!(key_at("[gears\n", 1), None);
    }

    #[test]
    fn the_span_of_a_key() {
        let s = key_span(TEXT, "gears.module_mm").unwrap();
        assert_eq!(&TEXT[s], "0.8");
        let s = key_span(TEXT, "cam.fourier[1].n").unwrap();
        assert!(TEXT[s].starts_with("[{ n = 2"));
        assert_eq!(key_span(TEXT, "gears.shift_circular"), None);
        assert_eq!(key_root("cam.fourier[0].n"), "cam.fourier");
    }
}
