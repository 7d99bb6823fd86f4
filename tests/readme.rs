//! The README is the front door and the pages of `docs/` the manual, so they
//! must not drift: every command in their `sh` blocks runs here, and the
//! lines right under a command that start with `# ` are output it must print
//! (compared line by line, in order, with runs of spaces collapsed). The
//! pages are the README and every Markdown file under `docs/` but the
//! references of [`REFERENCE_PAGES`]. Commands that open a window, serve a
//! page or are this suite itself cannot run inside a test; each is listed in
//! [`CHECKED_BY_CI`] with what checks it, and that list is checked against
//! `.ci/run`. The Python and MuJoCo pages ([`PYTHON_PAGES`]) are run whole,
//! `sh` and `python` blocks, by `python/tests/run_readme.py` in CI's fresh
//! virtual environment; their `mcone` commands run here too. A block that
//! nothing runs fails [`no_page_shows_a_command_that_nothing_runs`]. The
//! validation table's rows are checked against the command shown for them,
//! every link between the pages must lead to a file and a heading, and a
//! clone must stand on its own: no file points outside the repository.
#![allow(clippy::unwrap_used, missing_docs)]

#[path = "readme/links.rs"]
mod links;
#[path = "readme/pages.rs"]
mod pages;

use pages::{Block, Shown, blocks, commands, markdown_below, squash};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Markdown files under `docs/` whose blocks are not commands to run: (the
/// page, why).
const REFERENCE_PAGES: &[(&str, &str)] = &[
    (
        "docs/DESIGN.md",
        "the contract: its blocks are file formats and JSON documents, and the behaviour it specifies is tested by tests/cli*.rs and the core's tests",
    ),
    (
        "docs/BENCHMARKS.md",
        "measurements: each figure's command is timed for minutes on a named machine; CI runs every benchmark once (cargo test --benches)",
    ),
];

/// Pages, or one section of a page (`page#Heading`: the blocks under that
/// heading), whose every `sh` and `python` block CI runs in a fresh virtual
/// environment where only pip installs anything: the `PAGES` of
/// `python/tests/run_readme.py`, in the same order.
const PYTHON_PAGES: &[&str] = &[
    "README.md#Python",
    "docs/python.md",
    "docs/mujoco.md",
    "docs/closed-loop.md",
];

/// Languages of fenced blocks that hold no command: files and documents.
const NOT_COMMANDS: &[&str] = &["toml", "json", "text", "csv"];

/// Commands of the pages not run by this test nor by `run_readme.py`: (the
/// command, the line of `.ci/run` that runs it or its stand-in, why).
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
        "cargo bench -p motioncone-core --bench planning",
        "cargo test -p motioncone-core --benches",
        "timing only; CI runs each benchmark once, under cargo test",
    ),
];

/// The pages whose commands run: the README, then `docs/` but its references.
fn command_pages() -> Vec<String> {
    let mut out = vec!["README.md".to_string()];
    for page in markdown_below(Path::new(ROOT), "docs") {
        if !REFERENCE_PAGES.iter().any(|(p, _)| *p == page) {
            out.push(page);
        }
    }
    out
}

fn read(page: &str) -> String {
    std::fs::read_to_string(Path::new(ROOT).join(page)).unwrap()
}

/// Whether `block` of `page` is one `run_readme.py` runs.
fn run_in_python(page: &str, block: &Block) -> bool {
    PYTHON_PAGES.iter().any(|p| match p.split_once('#') {
        Some((file, heading)) => file == page && block.headings.iter().any(|h| h == heading),
        None => *p == page,
    })
}

/// How the commands this test runs itself begin: `mcone` (this package's
/// binary), and the core's examples.
const RUN_HERE: &[&str] = &[
    "mcone ",
    "cargo run --release --bin mcone -- ",
    "cargo run --release -p motioncone-core --example ",
];

/// A command this test runs itself: the program and its arguments.
fn runnable(command: &str) -> Option<(PathBuf, &str)> {
    let mcone = Path::new(env!("CARGO_BIN_EXE_mcone"));
    if let Some(a) = command.strip_prefix(RUN_HERE[0]) {
        return Some((mcone.to_path_buf(), a));
    }
    if let Some(a) = command.strip_prefix(RUN_HERE[1]) {
        return Some((mcone.to_path_buf(), a));
    }
    let rest = command.strip_prefix(RUN_HERE[2])?;
    let (name, a) = rest.split_once(" -- ").unwrap_or((rest, ""));
    Some((example(name), a))
}

/// What of `text` (the page `page`) nothing runs: one line per block or
/// command, empty when every command is run by this test, by CI or by
/// `run_readme.py`.
fn unrun(page: &str, text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for b in blocks(text) {
        let python = run_in_python(page, &b);
        match b.lang.as_str() {
            "sh" => {
                for s in commands(&b) {
                    let mine = RUN_HERE.iter().any(|p| s.command.starts_with(p));
                    let by_ci = CHECKED_BY_CI.iter().any(|(c, _, _)| *c == s.command);
                    if !(mine || by_ci || python) {
                        out.push(format!(
                            "{page} line {}: `{}` is neither an mcone command, a core example, listed in CHECKED_BY_CI nor on a page run_readme.py runs",
                            s.line, s.command
                        ));
                    }
                }
            }
            "python" if python => {}
            "python" => out.push(format!(
                "{page} line {}: a python block outside the pages run_readme.py runs (PYTHON_PAGES)",
                b.line
            )),
            lang if NOT_COMMANDS.contains(&lang) => {}
            lang => out.push(format!(
                "{page} line {}: a block labelled `{lang}`: label commands `sh` or `python` so that they are run, and files one of {NOT_COMMANDS:?}",
                b.line
            )),
        }
    }
    out
}

/// A scratch directory for one page, where its relative paths resolve:
/// `assets` and `tests` link to the repository's, and the files its
/// commands write land here, so each page's commands stand on their own.
fn workdir(page: &str) -> PathBuf {
    let name = page.replace(['/', '.'], "-");
    let dir = std::env::temp_dir().join(format!("motioncone-readme-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The shipped scenarios, and the test fixtures the pages lint and import.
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
fn run(page: &str, shown: &Shown, program: &Path, args: &str, dir: &Path) -> String {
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
        "{page} line {}: `{}` exited with {:?}:\n{}",
        shown.line,
        shown.command,
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    if args.split_whitespace().any(|a| a == "--json") {
        serde_json::from_str::<Value>(&stdout).unwrap_or_else(|e| {
            panic!(
                "{page} line {}: `{}` printed no JSON: {e}",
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
fn every_command_runs_and_prints_what_its_page_says() {
    let mut ran = Vec::new();
    for page in command_pages() {
        let dir = workdir(&page);
        let mut n = 0;
        for b in blocks(&read(&page)).iter().filter(|b| b.lang == "sh") {
            for s in commands(b) {
                let Some((program, args)) = runnable(&s.command) else {
                    continue;
                };
                let stdout = run(&page, &s, &program, args, &dir);
                n += 1;
                let lines: Vec<String> = stdout.lines().map(squash).collect();
                let mut from = 0;
                for want in &s.expect {
                    let Some(k) = lines[from..].iter().position(|l| l == want) else {
                        panic!(
                            "{page} line {}: `{}` should print (in order)\n  {want}\nbut printed:\n{stdout}",
                            s.line, s.command
                        );
                    };
                    from += k + 1;
                }
            }
        }
        ran.push((page, n));
        std::fs::remove_dir_all(&dir).ok();
    }
    let total: usize = ran.iter().map(|(_, n)| n).sum();
    assert!(total >= 25, "only {total} runnable commands in {ran:?}");
    for page in ["README.md", "docs/mcone.md", "docs/experiments.md"] {
        assert!(
            ran.iter().any(|(p, n)| p == page && *n > 0),
            "no command of {page} ran: {ran:?}"
        );
    }
}

#[test]
fn no_page_shows_a_command_that_nothing_runs() {
    let problems: Vec<String> = command_pages()
        .iter()
        .flat_map(|page| unrun(page, &read(page)))
        .collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    for (page, _) in REFERENCE_PAGES {
        assert!(
            Path::new(ROOT).join(page).is_file(),
            "REFERENCE_PAGES lists {page}, which is gone"
        );
    }
}

#[test]
fn the_check_finds_what_nothing_runs() {
    let page = "docs/new.md";
    let fine = "# New\n```sh\nmcone lint x.toml\n# x.toml: valid\n\ncargo test --workspace\n```\n```toml\n[object]\n```\n";
    assert!(unrun(page, fine).is_empty(), "{:?}", unrun(page, fine));
    for bad in [
        "```sh\nmake install\n```\n",
        "```python\nimport motioncone\n```\n",
        "```bash\nmcone lint x.toml\n```\n",
        "```\nmcone lint x.toml\n```\n",
    ] {
        assert_eq!(unrun(page, bad).len(), 1, "{bad:?} passed");
    }
    // A Python page may hold any command: run_readme.py runs them all.
    assert!(unrun("docs/python.md", "```sh\npip install x\n```\n```python\n1\n```\n").is_empty());
    // A section of the README is a Python page only under its heading.
    let readme = "## Python\n```python\n1\n```\n## Other\n```python\n2\n```\n";
    assert_eq!(unrun("README.md", readme).len(), 1);
}

#[test]
fn commands_the_test_cannot_run_are_run_by_ci() {
    let shown: Vec<String> = command_pages()
        .iter()
        .flat_map(|page| {
            blocks(&read(page))
                .iter()
                .filter(|b| b.lang == "sh")
                .flat_map(commands)
                .map(|s| s.command)
                .collect::<Vec<_>>()
        })
        .collect();
    let ci = read(".ci/run");
    for (command, ci_line, why) in CHECKED_BY_CI {
        assert!(
            shown.iter().any(|c| c == command),
            "CHECKED_BY_CI lists `{command}`, which no page shows any more"
        );
        assert!(
            ci.contains(ci_line),
            "`{command}` ({why}) needs `{ci_line}` in .ci/run"
        );
    }
}

#[test]
fn the_python_pages_are_the_ones_ci_runs_in_a_fresh_venv() {
    assert!(
        read(".ci/run").contains("python3 python/tests/run_readme.py --wheel"),
        ".ci/run no longer runs python/tests/run_readme.py"
    );
    // run_readme.py's `PAGES = (...)`: the quoted names, in order.
    let script = read("python/tests/run_readme.py");
    let start = script
        .find("\nPAGES = (")
        .expect("run_readme.py defines PAGES = (");
    let body = &script[start..start + script[start..].find("\n)").unwrap()];
    let listed: Vec<&str> = body.split('"').skip(1).step_by(2).collect();
    assert_eq!(
        listed, PYTHON_PAGES,
        "run_readme.py's PAGES and PYTHON_PAGES differ"
    );
    for p in PYTHON_PAGES {
        let (file, heading) = p.split_once('#').unwrap_or((p, ""));
        let n = blocks(&read(file))
            .iter()
            .filter(|b| matches!(b.lang.as_str(), "sh" | "python"))
            .filter(|b| heading.is_empty() || b.headings.iter().any(|h| h == heading))
            .count();
        assert!(n > 0, "{p} holds no sh or python block for run_readme.py");
    }
}

#[test]
fn the_readme_opens_with_the_two_commands_and_stays_short() {
    let text = read("README.md");
    let first: Vec<(usize, String)> = blocks(&text)
        .iter()
        .filter(|b| b.lang == "sh")
        .flat_map(commands)
        .take(2)
        .map(|s| (s.line, s.command))
        .collect();
    let names: Vec<&str> = first.iter().map(|(_, c)| c.as_str()).collect();
    assert_eq!(names, ["cargo run --release", "cargo test --workspace"]);
    assert!(first[1].0 <= 70, "the test command is at line {}", first[1].0);
    let n = text.lines().count();
    assert!(n <= 200, "the README has {n} lines; the rest belongs in docs/");
}

#[test]
fn the_validation_table_is_what_validate_prints() {
    let text = read("docs/experiments.md");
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
            "docs/experiments.md's validation table lacks the row\n{row}"
        );
    }
}
