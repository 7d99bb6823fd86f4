//! A scenario file saved over the text it was read from (DESIGN §5.9): the
//! values an edit changed are written in place, and everything the edit did
//! not touch — comments, blank lines, key order, number spelling — stays as
//! the user wrote it. What the viewer's *Save as TOML* writes for a document
//! that came from a file, so a save never strips a user's notes.
//!
//! `toml_edit` keeps each item's decoration (comments and whitespace); the
//! new values come from [`ScenarioFile::to_toml`], so both texts are the
//! same format and differ only where the file does.

use super::file::ScenarioFile;
use toml_edit::{DocumentMut, Item, Table, Value};

/// `file` written over `original` (the text it was read from): `original`
/// with just the changed values replaced, fields added where the edit added
/// them and removed where it removed them. Falls back to a fresh
/// [`ScenarioFile::to_toml`] when `original` is not TOML or the merge would
/// not read back as `file`, so what is written is always `file`.
pub fn update_toml(original: &str, file: &ScenarioFile) -> String {
    let fresh = file.to_toml();
    let (Ok(mut doc), Ok(new)) = (original.parse::<DocumentMut>(), fresh.parse::<DocumentMut>()) else {
        return fresh;
    };
    merge_table(doc.as_table_mut(), new.as_table());
    let merged = doc.to_string();
    match toml::from_str::<ScenarioFile>(&merged) {
        Ok(back) if back == *file => merged,
        _ => fresh,
    }
}

/// Make `old` hold `new`'s keys and values, keeping `old`'s decoration
/// wherever a key stays.
fn merge_table(old: &mut Table, new: &Table) {
    let gone: Vec<String> = old
        .iter()
        .map(|(k, _)| k.to_string())
        .filter(|k| !new.contains_key(k))
        .collect();
    for k in gone {
        old.remove(&k);
    }
    for (key, item) in new.iter() {
        match old.get_mut(key) {
            Some(slot) => merge_item(slot, item),
            None => {
                old.insert(key, item.clone());
            }
        }
    }
}

fn merge_item(old: &mut Item, new: &Item) {
    match (old, new) {
        (Item::Table(o), Item::Table(n)) => merge_table(o, n),
        (Item::ArrayOfTables(o), Item::ArrayOfTables(n)) => {
            // Pushers are matched by position: an edit renames, moves or
            // appends them, it does not reorder them.
            while o.len() > n.len() {
                o.remove(o.len() - 1);
            }
            for (k, t) in n.iter().enumerate() {
                match o.get_mut(k) {
                    Some(ot) => merge_table(ot, t),
                    None => o.push(t.clone()),
                }
            }
        }
        (Item::Value(o), Item::Value(n)) => {
            if !same_value(o, n) {
                // The new value in the old one's place, with the user's
                // comment; where they wrote none, with the unit `to_toml`
                // gives it.
                let commented = o
                    .decor()
                    .suffix()
                    .and_then(|s| s.as_str())
                    .is_some_and(|s| s.contains('#'));
                let decor = o.decor().clone();
                *o = n.clone();
                if commented {
                    *o.decor_mut() = decor;
                }
            }
        }
        // A field that changed kind (a table written inline, say): the new
        // form, as `to_toml` writes it.
        (o, n) => *o = n.clone(),
    }
}

/// Whether two TOML values mean the same (`25` and `25.0` do): only then
/// is the user's spelling kept. Numbers compare exactly: a value that moved
/// by a bit was edited.
#[allow(clippy::float_cmp)]
fn same_value(a: &Value, b: &Value) -> bool {
    let number = |v: &Value| match v {
        Value::Integer(i) => Some(*i.value() as f64),
        Value::Float(f) => Some(*f.value()),
        _ => None,
    };
    match (a, b) {
        (Value::String(x), Value::String(y)) => x.value() == y.value(),
        (Value::Boolean(x), Value::Boolean(y)) => x.value() == y.value(),
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y.iter()).all(|(p, q)| same_value(p, q))
        }
        (Value::InlineTable(x), Value::InlineTable(y)) => {
            x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| same_value(v, w)))
        }
        _ => match (number(a), number(b)) {
            (Some(x), Some(y)) => x == y,
            _ => false,
        },
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    const T: &str = include_str!("../../../assets/scenarios/t-shape-regrasp.toml");

    fn file(text: &str) -> ScenarioFile {
        toml::from_str(text).unwrap()
    }

    /// The lines of `a` that `b` changed, line by line (an edit of values
    /// keeps the layout, so the lines stay where they were).
    fn lost(a: &str, b: &str) -> Vec<String> {
        assert_eq!(a.lines().count(), b.lines().count(), "the layout changed:\n{b}");
        a.lines()
            .zip(b.lines())
            .filter(|(x, y)| x != y)
            .map(|(x, _)| x.to_string())
            .collect()
    }

    #[test]
    fn an_unedited_file_is_written_back_byte_for_byte() {
        assert_eq!(update_toml(T, &file(T)), T);
    }

    #[test]
    fn an_edit_changes_its_own_line_and_keeps_every_comment() {
        let mut f = file(T);
        f.grasp.force = Some(12.5);
        f.grasp.friction = 0.45;
        f.pusher[1].friction = 0.37;
        let out = update_toml(T, &f);
        assert_eq!(file(&out), f);
        let changed = lost(T, &out);
        assert_eq!(
            changed.len(),
            3,
            "only the three edited lines change: {changed:#?}"
        );
        // Every comment line of the original is still there.
        for l in T.lines().filter(|l| l.trim_start().starts_with('#')) {
            assert!(out.contains(l), "lost the comment {l:?}");
        }
        let line = |text: &str, key: &str| {
            text.lines()
                .find(|l| l.trim_start().starts_with(key))
                .unwrap()
                .to_string()
        };
        // A line the user commented keeps their comment; one without gets
        // its unit.
        let comment = |l: String| l.split_once('#').map(|(_, c)| c.to_string());
        assert_eq!(
            comment(line(&out, "friction = 0.45")),
            comment(line(T, "friction = 0.5"))
        );
        assert!(line(&out, "force").ends_with("# grip per finger, N"), "{out}");
    }

    #[test]
    fn pushers_added_and_removed_and_fields_cleared_read_back() {
        let mut f = file(T);
        let extra = f.pusher[0].clone();
        f.pusher.push(super::super::file::PusherFile {
            name: "extra".into(),
            ..extra
        });
        let out = update_toml(T, &f);
        assert_eq!(file(&out), f);
        f.pusher.truncate(1);
        f.object.com = None;
        let out = update_toml(&out, &f);
        assert_eq!(file(&out), f);
        assert!(
            out.starts_with(T.lines().next().unwrap()),
            "the header comment stays"
        );
    }

    #[test]
    fn text_that_is_not_toml_gives_the_fresh_file() {
        let f = file(T);
        assert_eq!(update_toml("this is [not toml", &f), f.to_toml());
    }
}
