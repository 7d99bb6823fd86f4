//! The README is the front door, so it must not drift: every command in its
//! `sh` code blocks runs here, and the lines right under a command that start
//! with `# ` are output it must print (compared line by line, in order, with
//! runs of spaces collapsed). Commands that open a window, serve a page or
//! are this suite itself cannot run inside a test; each is listed in
//! [`CHECKED_BY_CI`] with what checks it, and that list is checked against
//! `.ci/run`. The validation table's rows are checked against the command
//! the README shows for them. A clone must also stand on its own: no file
//! points outside the repository.
#![allow(clippy::unwrap_used, missing_docs)]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// README commands not run by this test: (the command, the line of
/// `.ci/run` that runs it or its stand-in, why).
const CHECKED_BY_CI: &[(&str, &str, &str)] = &[
    (
        "cargo run --release",
        "cargo test --workspace",
        "opens the viewer window: its snapshot tests draw the same app headlessly",
    ),
    (
        "cargo run --release -- assets/scenarios/rect-regrasp.toml",
        "cargo test --workspace",
        "opens the viewer window on a file: the viewer's tests open files the same way",
    ),
    (
        "web/serve.sh",
        "web/build.sh",
        "serves the page until stopped: CI builds the same site and drives it in Chromium",
    ),
    (
        "web/build.sh && (cd tests/web && npm ci) && node tests/web/e2e.mjs",
        "node tests/web/e2e.mjs",
        "the browser test, which CI runs",
    ),
    (
        "cargo test --workspace",
        "cargo test --workspace",
        "the test suite itself",
    ),
    (
        "UPDATE_SNAPSHOTS=1 cargo test -p motioncone-viewer",
        "cargo test --workspace",
        "rewrites the snapshots; the suite checks them",
    ),
    (
        "cargo bench -p motioncone-core --bench cones",
        "cargo test -p motioncone-core --benches",
        "timing only; CI runs each benchmark once, under cargo test",
    ),
    (
        "pip install './python[examples]'",
        "python/tests/run_readme.py --wheel",
        "CI runs the README's Python section in a fresh virtual environment with only pip, the wheel it built installed for ./python",
    ),
    (
        "python python/examples/grip_sweep.py",
        "python/tests/run_readme.py --wheel",
        "needs the installed wheel and matplotlib: CI runs the README's Python section (it exits 1 if a robust share is above its nominal one)",
    ),
    (
        "python python/examples/cone_slice.py",
        "python/tests/run_readme.py --wheel",
        "needs the installed wheel and matplotlib: CI runs the README's Python section",
    ),
    (
        "pip install './python[mujoco]'",
        "python/tests/run_readme.py --wheel",
        "the wheel with the MuJoCo extra: CI runs the README's Python section with only pip",
    ),
    (
        "python -m motioncone.mujoco plan.json",
        "python/tests/run_readme.py --wheel",
        "needs the wheel with MuJoCo: CI runs the README's Python section (and python/tests/test_mujoco.py replays every shipped plan)",
    ),
    (
        "python python/examples/mujoco_replay.py --plan plan.json",
        "python/tests/run_readme.py --wheel",
        "needs the wheel with MuJoCo and matplotlib: CI runs the README's Python section",
    ),
    (
        "cargo bench -p motioncone-core --bench planning",
        "cargo test -p motioncone-core --benches",
        "timing only; CI runs each benchmark once, under cargo test",
    ),
];

/// One command of a README `sh` block and the output it promises.
#[derive(Debug)]
struct Shown {
    line: usize,
    command: String,
    expect: Vec<String>,
}

fn readme() -> String {
    std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap()
}

/// Runs of whitespace collapsed to one space, trimmed.
fn squash(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Every command in the README's `sh` blocks, with its promised output.
fn shown_commands(text: &str) -> Vec<Shown> {
    let mut out: Vec<Shown> = Vec::new();
    let (mut in_sh, mut after_command, mut pending) = (false, false, String::new());
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim_end();
        if line.starts_with("```") {
            in_sh = !in_sh && line == "```sh";
            after_command = false;
            continue;
        }
        if !in_sh {
            continue;
        }
        if let Some(comment) = line.trim_start().strip_prefix('#') {
            if after_command {
                out.last_mut().unwrap().expect.push(squash(comment));
            }
            continue;
        }
        if line.trim().is_empty() {
            after_command = false;
            continue;
        }
        pending.push_str(line.trim());
        if let Some(head) = pending.strip_suffix('\\') {
            pending = format!("{} ", head.trim_end());
            continue;
        }
        out.push(Shown {
            line: i + 1,
            command: squash(&pending),
            expect: Vec::new(),
        });
        pending.clear();
        after_command = true;
    }
    out
}

/// A scratch directory where relative paths of the README resolve: `assets`
/// links to the repository's, and files the commands write land here.
fn workdir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("motioncone-readme-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The shipped scenarios, and the test fixtures the README lints.
    for name in ["assets", "tests"] {
        let link = dir.join(name);
        if !link.exists() {
            #[cfg(unix)]
            std::os::unix::fs::symlink(Path::new(ROOT).join(name), &link).unwrap();
        }
    }
    dir
}

/// The binary of the core's example `name`, built beside this test (`cargo
/// test --workspace` builds every example; a lone `cargo test --test readme`
/// builds it here).
fn example(name: &str) -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let bin = exe
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("examples")
        .join(name);
    if !bin.exists() {
        let status = Command::new(env!("CARGO"))
            .args(["build", "-p", "motioncone-core", "--example", name])
            .current_dir(ROOT)
            .status()
            .unwrap();
        assert!(status.success(), "cannot build the example {name}");
    }
    bin
}

/// Run one command line of `program` (`> FILE` redirects stdout); its stdout.
fn run(shown: &Shown, program: &Path, args: &str, dir: &Path) -> String {
    let (args, redirect) = match args.split_once(" > ") {
        Some((a, f)) => (a, Some(f.trim())),
        None => (args, None),
    };
    let out = Command::new(program)
        .args(args.split_whitespace())
        .current_dir(dir)
        .output()
        .unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert!(
        out.status.success(),
        "README line {}: `{}` exited with {:?}:\n{}",
        shown.line,
        shown.command,
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    if args.split_whitespace().any(|a| a == "--json") {
        serde_json::from_str::<Value>(&stdout).unwrap_or_else(|e| {
            panic!(
                "README line {}: `{}` printed no JSON: {e}",
                shown.line, shown.command
            )
        });
    }
    if let Some(f) = redirect {
        std::fs::write(dir.join(f), &stdout).unwrap();
    }
    stdout
}

#[test]
fn every_readme_command_runs_and_prints_what_the_readme_says() {
    let text = readme();
    let shown = shown_commands(&text);
    let dir = workdir();
    let mut ran = 0;
    for s in &shown {
        let mcone = Path::new(env!("CARGO_BIN_EXE_mcone"));
        let runnable = if let Some(a) = s.command.strip_prefix("mcone ") {
            Some((mcone.to_path_buf(), a))
        } else if let Some(a) = s.command.strip_prefix("cargo run --release --bin mcone -- ") {
            Some((mcone.to_path_buf(), a))
        } else if let Some(rest) = s
            .command
            .strip_prefix("cargo run --release -p motioncone-core --example ")
        {
            let (name, a) = rest.split_once(" -- ").unwrap_or((rest, ""));
            Some((example(name), a))
        } else {
            None
        };
        let Some((program, args)) = runnable else {
            assert!(
                CHECKED_BY_CI.iter().any(|(c, _, _)| *c == s.command),
                "README line {}: `{}` is neither an mcone command, a core example nor listed in CHECKED_BY_CI",
                s.line,
                s.command
            );
            continue;
        };
        let stdout = run(s, &program, args, &dir);
        ran += 1;
        let lines: Vec<String> = stdout.lines().map(squash).collect();
        let mut from = 0;
        for want in &s.expect {
            let found = lines[from..].iter().position(|l| l == want);
            let Some(k) = found else {
                panic!(
                    "README line {}: `{}` should print (in order)\n  {want}\nbut printed:\n{stdout}",
                    s.line, s.command
                );
            };
            from += k + 1;
        }
    }
    assert!(ran >= 10, "only {ran} runnable commands found in the README");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn commands_the_test_cannot_run_are_run_by_ci() {
    let text = readme();
    let shown: Vec<String> = shown_commands(&text).into_iter().map(|s| s.command).collect();
    let ci = std::fs::read_to_string(Path::new(ROOT).join(".ci/run")).unwrap();
    for (command, ci_line, why) in CHECKED_BY_CI {
        assert!(
            shown.iter().any(|c| c == command),
            "CHECKED_BY_CI lists `{command}`, which the README no longer shows"
        );
        assert!(
            ci.contains(ci_line),
            "`{command}` ({why}) needs `{ci_line}` in .ci/run"
        );
    }
}

#[test]
fn the_validation_table_is_what_validate_prints() {
    let text = readme();
    let out = Command::new(env!("CARGO_BIN_EXE_mcone"))
        .args([
            "validate",
            "assets/scenarios/rect-validation.toml",
            "--pushes",
            "2000",
            "--seed",
            "0",
        ])
        .args(["--refine", "1,2,4,8,16", "--json"])
        .current_dir(ROOT)
        .output()
        .unwrap();
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut tables = vec![("polyhedral (paper)".to_string(), d["table"].clone())];
    for r in d["refined"].as_array().unwrap() {
        tables.push((format!("refined, K = {}", r["k"]), r["table"].clone()));
    }
    for (name, t) in tables {
        let n = |k: &str| t[k].as_u64().unwrap();
        let dis = n("inside_slip") + n("outside_stick");
        let pct = 100.0 * dis as f64 / 2000.0;
        let pct = if dis == 0 {
            "0 %".to_string()
        } else {
            format!("{pct:.2} %")
        };
        let row = format!(
            "| {name} | {} | {} | {} | {} | {pct} |",
            n("inside_stick"),
            n("inside_slip"),
            n("outside_stick"),
            n("outside_slip")
        );
        assert!(
            text.contains(&row),
            "the README's validation table lacks the row\n{row}"
        );
    }
}

#[test]
fn no_file_points_outside_the_repository() {
    // Built from parts so that this file does not match itself.
    let outside = ["..", "/shared"].concat();
    let mut offenders = Vec::new();
    let mut stack = vec![PathBuf::from(ROOT)];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().to_string();
            if path.is_dir() {
                if !["target", ".git", "node_modules", "dist"].contains(&name.as_str()) {
                    stack.push(path);
                }
            } else if let Ok(text) = std::fs::read_to_string(&path)
                && text.contains(&outside)
            {
                offenders.push(path.display().to_string());
            }
        }
    }
    assert!(
        offenders.is_empty(),
        "these files point outside the repository: {offenders:?}"
    );
}

#[test]
fn the_parser_reads_commands_continuations_and_promised_output() {
    let text = "x\n```sh\n# what it is\nmcone a \\\n   b\n# out 1\n#   out   2\n\nmcone c\n```\n```toml\nmcone no\n```\n";
    let s = shown_commands(text);
    assert_eq!(s.len(), 2);
    assert_eq!(s[0].command, "mcone a b");
    assert_eq!(s[0].expect, ["out 1", "out 2"]);
    assert_eq!(s[1].command, "mcone c");
    assert!(s[1].expect.is_empty());
}
