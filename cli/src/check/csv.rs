//! `mcone check --csv`: the results as CSV on stdout, one row per pusher
//! and twist (DESIGN §6.2), for tables of many twists: a tenth of the JSON's
//! size (docs/BENCHMARKS.md), read by `numpy.genfromtxt` or pandas as it is.

use super::CheckDoc;
use crate::Invalid;
use std::io::Write;

/// Write `doc` as CSV on stdout: the header names each column and its unit;
/// `robust` adds the box's columns, and on a `table` the grip interval is
/// left out, as in the readable table (nothing grips there).
pub fn write(doc: &CheckDoc, robust: bool, table: bool) -> Result<(), Invalid> {
    let stdout = std::io::stdout();
    // One buffered writer for the whole table: a line per write would make
    // 100 000 rows 100 000 system calls.
    let mut w = std::io::BufWriter::new(stdout.lock());
    let mut header = String::from("pusher,vx_mm_s,vz_mm_s,w_deg_s,sticks,in_polyhedral");
    if !table {
        header.push_str(",grip_min_n,grip_max_n");
    }
    if robust {
        header.push_str(",robust_sticks");
        if !table {
            header.push_str(",robust_grip_min_n,robust_grip_max_n");
        }
    }
    header.push_str(",certain,outcomes");
    let result = (|| -> std::io::Result<()> {
        writeln!(w, "{header}")?;
        for p in &doc.pushers {
            let name = field(&p.name);
            for r in &p.results {
                let mut row = format!(
                    "{name},{},{},{},{},{}",
                    num(r.twist[0]),
                    num(r.twist[1]),
                    num(r.twist[2]),
                    u8::from(r.sticks),
                    r.in_polyhedral.map_or(String::new(), |b| u8::from(b).to_string())
                );
                if !table {
                    row.push_str(&interval(r.grip_interval));
                }
                if robust {
                    row.push(',');
                    row.push_str(&r.robust_sticks.map_or(String::new(), |b| u8::from(b).to_string()));
                    if !table {
                        row.push_str(&interval(r.robust_grip_interval.flatten()));
                    }
                }
                let modes: Vec<&str> = r.outcomes.iter().map(|o| o.mode.as_str()).collect();
                row.push_str(&format!(",{},{}", u8::from(r.certain), field(&modes.join("; "))));
                writeln!(w, "{row}")?;
            }
        }
        w.flush()
    })();
    if let Err(e) = result {
        crate::output::stdout_failed(&e);
    }
    Ok(())
}

/// `,min,max` of a grip interval: both empty when no grip sticks, `inf`
/// for an unbounded maximum (what NumPy and pandas read as infinity).
fn interval(i: Option<(f64, Option<f64>)>) -> String {
    match i {
        None => ",,".to_string(),
        Some((lo, hi)) => format!(",{},{}", num(lo), hi.map_or("inf".to_string(), num)),
    }
}

/// A number that reads back to the same `f64`: the shortest such digits,
/// in exponent form outside `[1e-5, 1e15)` (so `1e300` is not 301 digits),
/// and never a negative zero.
fn num(x: f64) -> String {
    let x = x + 0.0;
    let a = x.abs();
    if a == 0.0 || (1e-5..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
fn field(x: &str) -> String {
    if x.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", x.replace('"', "\"\""))
    } else {
        x.to_string()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn numbers_read_back_and_fields_are_quoted() {
        for x in [0.1, -2.5, 1e300, 1.5e-8, 123_456.789, -0.0] {
            let s = super::num(x);
            assert_eq!(s.parse::<f64>().ok(), Some(x + 0.0), "{s}");
            assert!(s.len() < 25 && !s.starts_with("-0"), "{s}");
        }
        assert_eq!(super::field("pivot a, slide +t"), "\"pivot a, slide +t\"");
        assert_eq!(super::field("left"), "left");
        assert_eq!(super::interval(None), ",,");
        assert_eq!(super::interval(Some((0.0, None))), ",0,inf");
    }
}
