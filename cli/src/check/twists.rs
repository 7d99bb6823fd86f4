//! The twists `mcone check` judges: `--twist VX,VZ,W`, or a file of them
//! as people write one (DESIGN §6.2): numbers separated by commas or by
//! whitespace (`np.savetxt`'s default), `#` comments, blank lines, and one
//! header line of names (`vx,vz,omega`) before the first twist.

use crate::Invalid;
use motioncone_core::scenario::read_text_kind;
use motioncone_core::units::twist_refusal;
use std::path::Path;

/// What a twist file should be, said when it is not text.
const TWIST_FILE_IS_TEXT: &str = "a twist file is text, one vx, vz, w per line";

/// Longest piece of a bad line echoed in a refusal, in characters.
const ECHO_CHARS: usize = 40;

/// The twists of `--twist` or `--twists` (mm/s, mm/s, deg/s), each checked
/// by `units::twist_refusal`; a refusal names the flag, or the file and line.
pub fn read(twist: Option<[f64; 3]>, file: Option<&Path>) -> Result<Vec<[f64; 3]>, Invalid> {
    if let Some(t) = twist {
        if let Some(reason) = twist_refusal(t) {
            return Err(Invalid(format!("--twist: {reason}")));
        }
        return Ok(vec![t]);
    }
    let Some(path) = file else {
        return Err(Invalid("give --twist VX,VZ,W or --twists FILE".into()));
    };
    let text = read_text_kind(path, TWIST_FILE_IS_TEXT)?;
    parse(&text).map_err(|(line, reason)| match line {
        Some(n) => Invalid(format!("{}: line {n}: {reason}", path.display())),
        None => Invalid(format!("{}: {reason}", path.display())),
    })
}

/// The twists of a file's text, or the line (1-based, `None` for the
/// whole file) and the reason it is refused.
fn parse(text: &str) -> Result<Vec<[f64; 3]>, (Option<usize>, String)> {
    // Spreadsheets save UTF-8 with a byte-order mark.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut out = Vec::new();
    let mut first = true;
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields = fields(line);
        let bad = |reason: String| (Some(n + 1), reason);
        // A header names the columns: a first line with no number in it.
        if fields.iter().all(|f| f.parse::<f64>().is_err()) {
            if std::mem::take(&mut first) {
                continue;
            }
            return Err(bad(format!(
                "a line of names (\"{}\") can only be the header, before the first twist",
                echo(line)
            )));
        }
        first = false;
        let t = twist(&fields, line).map_err(bad)?;
        if let Some(reason) = twist_refusal(t) {
            return Err(bad(reason));
        }
        out.push(t);
    }
    if out.is_empty() {
        return Err((None, "no twists in the file".into()));
    }
    Ok(out)
}

/// A line's fields: split at commas when it has any (each field trimmed,
/// so `1, 2, 3` reads), else at runs of whitespace (spaces or tabs).
fn fields(line: &str) -> Vec<&str> {
    if line.contains(',') {
        line.split(',').map(str::trim).collect()
    } else {
        line.split_whitespace().collect()
    }
}

/// Three finite numbers from the `fields` of `line`, or what is wrong.
fn twist(fields: &[&str], line: &str) -> Result<[f64; 3], String> {
    if fields.len() != 3 {
        return Err(format!(
            "expected three numbers vx, vz, w separated by commas or spaces, got \"{}\"",
            echo(line)
        ));
    }
    let mut t = [0.0_f64; 3];
    for (x, f) in t.iter_mut().zip(fields) {
        *x = f
            .parse()
            .map_err(|_| format!("\"{}\" is not a number", echo(f)))?;
        if !x.is_finite() {
            return Err(format!("\"{f}\" is not finite"));
        }
    }
    Ok(t)
}

/// `s` as echoed in a refusal: at most `ECHO_CHARS` characters.
fn echo(s: &str) -> String {
    if s.chars().count() <= ECHO_CHARS {
        s.to_string()
    } else {
        format!("{}…", s.chars().take(ECHO_CHARS).collect::<String>())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod tests {
    use super::parse;

    #[test]
    fn commas_spaces_tabs_comments_and_a_header_read() {
        let text = "\u{feff}vx vz omega\n# a comment\n10 0 0\n1.5e1\t-2\t3 # tail\n\n1, 2 ,3\n";
        assert_eq!(
            parse(text).unwrap(),
            [[10.0, 0.0, 0.0], [15.0, -2.0, 3.0], [1.0, 2.0, 3.0]]
        );
        // np.savetxt's default: a '# ' header and %.18e numbers.
        let np = "# vx vz w\n1.000000000000000000e+01 0.000000000000000000e+00 -5.000000000000000000e-01\n";
        assert_eq!(parse(np).unwrap(), [[10.0, 0.0, -0.5]]);
    }

    #[test]
    fn bad_rows_name_their_line() {
        let (line, why) = parse("vx,vz,w\n1,0,0\nvx,vz,w\n").unwrap_err();
        assert_eq!(line, Some(3));
        assert_eq!(
            why,
            "a line of names (\"vx,vz,w\") can only be the header, before the first twist"
        );
        let (line, why) = parse("1 2\n").unwrap_err();
        assert_eq!(line, Some(1), "a first line with numbers is no header");
        assert_eq!(
            why,
            "expected three numbers vx, vz, w separated by commas or spaces, got \"1 2\""
        );
        let (line, why) = parse("# c\n\n1,,2\n").unwrap_err();
        assert_eq!((line, why.as_str()), (Some(3), "\"\" is not a number"));
        let (line, why) = parse("1 x 0\n").unwrap_err();
        assert_eq!((line, why.as_str()), (Some(1), "\"x\" is not a number"));
        let (line, why) = parse("nan 0 0\n").unwrap_err();
        assert_eq!((line, why.as_str()), (Some(1), "\"nan\" is not finite"));
        let (line, why) = parse("# only\nvx vz w\n").unwrap_err();
        assert_eq!((line, why.as_str()), (None, "no twists in the file"));
        let long = format!("{} 1", "9".repeat(100));
        let (_, why) = parse(&long).unwrap_err();
        assert!(why.ends_with("…\""), "{why}");
    }
}
