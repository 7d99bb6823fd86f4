//! The viewer's modules import one way (ARCHITECTURE.md, "The viewer's
//! modules"): document and model below, the panels above them, commands
//! between the panels and the app, the app on top. This test reads every
//! `viewer/src/**/*.rs`, collects the crate-local paths each module names
//! (`use crate::…`, `super::…`, `self::…`, a child module's name, and
//! `crate::…` anywhere in the code), and fails naming the first import cycle
//! it finds, with the file and the path behind each of its edges.
//!
//! Granularity, two of them. The top-level modules of `lib.rs` (`app`,
//! `ui`, `tour`, `link`, …), each with all of its files: their graph must
//! be a DAG. And file by file (`ui::top_bar`, `app::commands`), where a
//! module and its own submodules may name each other (one module split into
//! files, as the app's `impl ViewerApp` across `app/*.rs`): no cycle but
//! the few listed in [`FILE_TANGLES`], between pictures inside `ui/`, so
//! that none is added unseen.
//! Code under `#[cfg(test)]` is left out: a unit test may use any module to
//! build its fixture, and it ships in no build.
//!
//! The scanner is by hand, not `syn`: the viewer needs no parser otherwise,
//! and skipping comments, strings and test items is all the lexing it takes.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// A token of Rust source: an identifier or one punctuation mark (`::` is one).
#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Punct(&'static str),
}

/// `src` as tokens, comments, string and character literals left out.
fn lex(src: &str) -> Vec<Tok> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    let at = |i: usize| chars.get(i).copied().unwrap_or('\0');
    while i < chars.len() {
        let c = chars[i];
        if c == '/' && at(i + 1) == '/' {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if chars[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if c == '"' || ((c == 'b' || c == 'c') && at(i + 1) == '"') {
            i += if c == '"' { 1 } else { 2 };
            while i < chars.len() && chars[i] != '"' {
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
        } else if (c == 'r' || (c == 'b' && at(i + 1) == 'r')) && {
            let k = i + if c == 'r' { 1 } else { 2 };
            let mut h = k;
            while at(h) == '#' {
                h += 1;
            }
            at(h) == '"' && (i == 0 || !is_ident(chars[i - 1]))
        } {
            // A raw string: r"…", r#"…"#, br"…".
            let mut k = i + if c == 'r' { 1 } else { 2 };
            let mut hashes = 0;
            while at(k) == '#' {
                hashes += 1;
                k += 1;
            }
            k += 1;
            loop {
                if k >= chars.len() {
                    break;
                }
                if chars[k] == '"' && (1..=hashes).all(|h| at(k + h) == '#') {
                    k += 1 + hashes;
                    break;
                }
                k += 1;
            }
            i = k;
        } else if c == '\'' {
            // A character literal ('x', '\n', '\u{1F600}'), else a lifetime.
            if at(i + 1) == '\\' {
                i += 3;
                while i < chars.len() && chars[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if at(i + 2) == '\'' {
                i += 3;
            } else {
                i += 1;
            }
        } else if is_ident(c) {
            let start = i;
            while i < chars.len() && is_ident(chars[i]) {
                i += 1;
            }
            let word: String = chars[start..i].iter().collect();
            // Numbers are no identifiers.
            if !c.is_ascii_digit() {
                out.push(Tok::Ident(word));
            }
        } else if c == ':' && at(i + 1) == ':' {
            out.push(Tok::Punct("::"));
            i += 2;
        } else {
            let p = match c {
                '{' => "{",
                '}' => "}",
                '(' => "(",
                ')' => ")",
                '[' => "[",
                ']' => "]",
                ',' => ",",
                ';' => ";",
                '#' => "#",
                '*' => "*",
                _ => "",
            };
            if !p.is_empty() {
                out.push(Tok::Punct(p));
            }
            i += 1;
        }
    }
    out
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

fn ident(t: Option<&Tok>) -> Option<&str> {
    match t {
        Some(Tok::Ident(s)) => Some(s),
        _ => None,
    }
}

/// `toks` without the items under `#[cfg(test)]` (and `#[cfg(all(test, …))]`),
/// and the names of the test-only modules declared in other files (`mod tests;`).
fn without_tests(toks: &[Tok]) -> (Vec<Tok>, Vec<String>) {
    let mut out = Vec::new();
    let mut test_files = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        if toks[i] == Tok::Punct("#") && toks.get(i + 1) == Some(&Tok::Punct("[")) {
            // The attribute's tokens, to its closing bracket.
            let mut depth = 0;
            let mut j = i + 1;
            while j < toks.len() {
                match toks[j] {
                    Tok::Punct("[") => depth += 1,
                    Tok::Punct("]") => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    _ => {}
                }
                j += 1;
            }
            let attr = &toks[i + 2..j.min(toks.len())];
            let test_only = ident(attr.first()) == Some("cfg")
                && attr.iter().any(|t| ident(Some(t)) == Some("test"))
                && !attr.iter().any(|t| ident(Some(t)) == Some("not"));
            if !test_only {
                out.extend_from_slice(&toks[i..=j.min(toks.len() - 1)]);
                i = j + 1;
                continue;
            }
            // Skip the item: to its `;`, or through its braces if they come first.
            let mut k = j + 1;
            let mut depth = 0;
            while k < toks.len() {
                match toks[k] {
                    Tok::Punct("{") => depth += 1,
                    Tok::Punct("}") => {
                        depth -= 1;
                        if depth == 0 {
                            break;
                        }
                    }
                    Tok::Punct(";") if depth == 0 => break,
                    _ => {}
                }
                k += 1;
            }
            let item = &toks[j + 1..k.min(toks.len())];
            if let [.., Tok::Ident(m), Tok::Ident(name)] = item
                && m == "mod"
                && toks.get(k) == Some(&Tok::Punct(";"))
            {
                test_files.push(name.clone());
            }
            i = k + 1;
        } else {
            out.push(toks[i].clone());
            i += 1;
        }
    }
    (out, test_files)
}

/// The full paths of the `use` tree starting at `toks[*i]` (after `use`),
/// `prefix` before them; `*i` is left after the tree.
fn use_tree(toks: &[Tok], i: &mut usize, prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    let mut path = prefix;
    loop {
        match toks.get(*i) {
            Some(Tok::Ident(s)) if s == "as" => {
                *i += 2;
                break;
            }
            Some(Tok::Ident(s)) => {
                path.push(s.clone());
                *i += 1;
            }
            Some(Tok::Punct("::")) => *i += 1,
            Some(Tok::Punct("{")) => {
                *i += 1;
                loop {
                    match toks.get(*i) {
                        Some(Tok::Punct("}")) => {
                            *i += 1;
                            return;
                        }
                        Some(Tok::Punct(",")) => *i += 1,
                        None => return,
                        _ => use_tree(toks, i, path.clone(), out),
                    }
                }
            }
            Some(Tok::Punct("*")) => {
                *i += 1;
                break;
            }
            _ => break,
        }
    }
    out.push(path);
}

/// Every crate-local path `toks` names, as written (first segment `crate`,
/// `super`, `self` or a name in `children`).
fn paths(toks: &[Tok], children: &BTreeSet<String>) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        if ident(toks.get(i)) == Some("use") {
            i += 1;
            if toks.get(i) == Some(&Tok::Punct("::")) {
                i += 1;
            }
            use_tree(toks, &mut i, Vec::new(), &mut out);
            continue;
        }
        let start = ident(toks.get(i));
        let after_path = i > 0 && toks[i - 1] == Tok::Punct("::");
        let local = start.is_some_and(|s| matches!(s, "crate" | "super" | "self") || children.contains(s));
        if local && !after_path && toks.get(i + 1) == Some(&Tok::Punct("::")) {
            let mut path = Vec::new();
            while let Some(s) = ident(toks.get(i)) {
                path.push(s.to_string());
                if toks.get(i + 1) != Some(&Tok::Punct("::")) {
                    break;
                }
                i += 2;
            }
            out.push(path);
        }
        i += 1;
    }
    out.retain(|p| {
        p.first()
            .is_some_and(|s| matches!(s.as_str(), "crate" | "super" | "self") || children.contains(s))
    });
    out
}

/// The module a source file is: `src/ui/top_bar.rs` is `ui::top_bar`,
/// `src/app/mod.rs` is `app`, `src/lib.rs` the crate root (empty).
fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib" | "main")) {
        parts.pop();
    }
    parts
}

/// The absolute module path `path` (as written in module `m`) points into.
fn resolve(m: &[String], path: &[String]) -> Vec<String> {
    let mut base = m.to_vec();
    let mut rest = path;
    match path.first().map(String::as_str) {
        Some("crate") => {
            base.clear();
            rest = &path[1..];
        }
        Some("self") => rest = &path[1..],
        Some("super") => {
            while rest.first().map(String::as_str) == Some("super") {
                base.pop();
                rest = &rest[1..];
            }
        }
        _ => {}
    }
    base.extend(rest.iter().cloned());
    base
}

/// One edge of the graph: from module, to module, and the first file and
/// path that made it.
type Edges = BTreeMap<(String, String), (String, String)>;

/// What a node of the graph is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Grain {
    /// A top-level module of `lib.rs` with all its files.
    TopLevel,
    /// One file's module (`ui::top_bar`); a module and its own submodules
    /// (`app` and `app::commands`) may name each other.
    File,
}

/// The top-level import graph of the sources `files` (`(path under src/,
/// text)`): `a → b` when a file of module `a` names a path into `b`.
fn graph(files: &[(String, String)]) -> Edges {
    graph_of(files, Grain::TopLevel)
}

/// The import graph of `files` at grain `grain`.
fn graph_of(files: &[(String, String)], grain: Grain) -> Edges {
    let modules: BTreeSet<Vec<String>> = files.iter().map(|(p, _)| module_of(Path::new(p))).collect();
    // Files that are test modules of their parent (`#[cfg(test)] mod tests;`).
    let mut test_only: BTreeSet<Vec<String>> = BTreeSet::new();
    for (path, text) in files {
        let m = module_of(Path::new(path));
        for name in without_tests(&lex(text)).1 {
            test_only.insert([m.clone(), vec![name]].concat());
        }
    }
    let mut edges = Edges::new();
    for (path, text) in files {
        let m = module_of(Path::new(path));
        if test_only.iter().any(|t| m.starts_with(t)) {
            continue;
        }
        if m.is_empty() {
            continue; // the crate root declares the modules; it is no layer
        }
        let (toks, _) = without_tests(&lex(text));
        let children: BTreeSet<String> = modules
            .iter()
            .filter(|c| c.len() == m.len() + 1 && c.starts_with(&m))
            .filter_map(|c| c.last().cloned())
            .collect();
        for p in paths(&toks, &children) {
            let target = resolve(&m, &p);
            // The module the path names: the longest module it starts with
            // (not a crate-root item such as `ViewerApp`).
            let Some(to) = (1..=target.len())
                .rev()
                .map(|k| target[..k].to_vec())
                .find(|t| modules.contains(t))
            else {
                continue;
            };
            let (from, to) = match grain {
                Grain::TopLevel => (m[..1].to_vec(), to[..1].to_vec()),
                Grain::File => (m.clone(), to),
            };
            // Within one module (and, file by file, between a module and
            // its own submodules) names are free.
            if from.starts_with(&to) || to.starts_with(&from) {
                continue;
            }
            edges
                .entry((from.join("::"), to.join("::")))
                .or_insert_with(|| (path.clone(), p.join("::")));
        }
    }
    edges
}

/// A cycle of `edges` (its modules in order, the first repeated last), if
/// there is one.
fn cycle(edges: &Edges) -> Option<Vec<String>> {
    let mut next: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (a, b) in edges.keys() {
        next.entry(a).or_default().push(b);
    }
    // Depth-first search with the path on a stack: an edge back into the
    // stack closes a cycle.
    fn visit<'a>(
        n: &'a str,
        next: &BTreeMap<&'a str, Vec<&'a str>>,
        stack: &mut Vec<&'a str>,
        done: &mut BTreeSet<&'a str>,
    ) -> Option<Vec<String>> {
        if let Some(k) = stack.iter().position(|s| *s == n) {
            let mut c: Vec<String> = stack[k..].iter().map(|s| s.to_string()).collect();
            c.push(n.to_string());
            return Some(c);
        }
        if !done.insert(n) {
            return None;
        }
        stack.push(n);
        for m in next.get(n).into_iter().flatten() {
            if let Some(c) = visit(m, next, stack, done) {
                return Some(c);
            }
        }
        stack.pop();
        None
    }
    let mut done = BTreeSet::new();
    let starts: Vec<&str> = next.keys().copied().collect();
    starts
        .into_iter()
        .find_map(|n| visit(n, &next, &mut Vec::new(), &mut done))
}

/// The strongly connected parts of `edges` with more than one module:
/// each module in one imports every other, through the others.
fn tangles(edges: &Edges) -> Vec<BTreeSet<String>> {
    let mut next: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for (a, b) in edges.keys() {
        next.entry(a).or_default().push(b);
    }
    let reach = |from: &str| {
        let mut seen = BTreeSet::new();
        let mut todo = vec![from];
        while let Some(n) = todo.pop() {
            for m in next.get(n).into_iter().flatten() {
                if seen.insert(m.to_string()) {
                    todo.push(m);
                }
            }
        }
        seen
    };
    let reached: BTreeMap<&str, BTreeSet<String>> = next.keys().map(|n| (*n, reach(n))).collect();
    let mut out: Vec<BTreeSet<String>> = Vec::new();
    for (n, r) in &reached {
        let part: BTreeSet<String> = (r.iter())
            .filter(|m| reached.get(m.as_str()).is_some_and(|back| back.contains(*n)))
            .cloned()
            .chain(std::iter::once(n.to_string()))
            .collect();
        if part.len() > 1 && !out.contains(&part) {
            out.push(part);
        }
    }
    out
}

/// The cycle as a message: each edge with the file and path behind it.
fn describe(c: &[String], edges: &Edges) -> String {
    let mut s = format!("import cycle: {}\n", c.join(" → "));
    for w in c.windows(2) {
        if let Some((file, path)) = edges.get(&(w[0].clone(), w[1].clone())) {
            s += &format!("  {} → {}: src/{file} names {path}\n", w[0], w[1]);
        }
    }
    s
}

/// Every `.rs` file under `dir`, as `(path under root, text)`.
fn sources(root: &Path, dir: &Path, out: &mut Vec<(String, String)>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(Result::ok)
        .map(|e| e.path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            sources(root, &p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            let rel = p
                .strip_prefix(root)
                .unwrap_or(&p)
                .to_string_lossy()
                .replace('\\', "/");
            out.push((rel, text));
        }
    }
}

fn viewer_sources() -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    sources(&root, &root, &mut files);
    files
}

#[test]
fn the_viewers_modules_import_without_a_cycle() {
    let files = viewer_sources();
    assert!(files.len() > 40, "read only {} files", files.len());
    let edges = graph(&files);
    // The scanner sees the imports that must be there, so a scanner that
    // saw nothing could not pass.
    for (a, b) in [
        ("app", "ui"),
        ("app", "command"),
        ("ui", "model"),
        ("tour", "command"),
    ] {
        assert!(
            edges.contains_key(&(a.to_string(), b.to_string())),
            "no edge {a} → {b} found: {:?}",
            edges.keys().collect::<Vec<_>>()
        );
    }
    if let Some(c) = cycle(&edges) {
        panic!("{}", describe(&c, &edges));
    }
}

/// The cycles left between files of one top-level module, each within the
/// panels (`ui/`): a panel's file imports a helper of another's, which
/// imports it back for its colours, its types or its widgets
/// (`twist_view::{WARN, color32}` in `slice_view` and `bend_view`,
/// `plan_view::Outcome` in `plan_job`, `grasp_view::View` in
/// `grasp_handles`, `controls::{Refusal, slider, …}` in `object_controls`,
/// whose `pushers` the physics controls draw). They are listed so that no
/// new one comes in unseen; untangling one (moving the shared item to a
/// file below both) fails this test until its entry goes.
const FILE_TANGLES: &[&[&str]] = &[
    &["ui::bend_view", "ui::slice_view", "ui::twist_view"],
    &["ui::controls", "ui::object_controls"],
    &["ui::grasp_handles", "ui::grasp_view"],
    &["ui::plan_job", "ui::plan_view"],
];

#[test]
fn file_by_file_no_cycle_but_the_known_ones() {
    let edges = graph_of(&viewer_sources(), Grain::File);
    // Edges between files: `ui::side_panel` imports `ui::controls`.
    assert!(
        edges.contains_key(&("ui::side_panel".to_string(), "ui::controls".to_string())),
        "{:?}",
        edges.keys().collect::<Vec<_>>()
    );
    let known: Vec<BTreeSet<String>> = FILE_TANGLES
        .iter()
        .map(|t| t.iter().map(|m| m.to_string()).collect())
        .collect();
    let found = tangles(&edges);
    let new: Vec<String> = (found.iter())
        .filter(|t| !known.contains(t))
        .map(|t| {
            let inner: Edges = (edges.iter())
                .filter(|((a, b), _)| t.contains(a) && t.contains(b))
                .map(|(k, v)| (k.clone(), v.clone()))
                .collect();
            describe(&cycle(&inner).unwrap_or_default(), &inner)
        })
        .collect();
    assert!(new.is_empty(), "new cycles:\n{}", new.join(""));
    for t in &known {
        assert!(
            found.contains(t),
            "{t:?} is no longer a cycle: take it off FILE_TANGLES"
        );
    }
}

/// The panels do not reach into the app: nothing but the app itself (and
/// the crate root, which declares it) names `crate::app`.
#[test]
fn only_the_app_names_the_app() {
    let edges = graph(&viewer_sources());
    let into_app: Vec<String> = (edges.iter())
        .filter(|((_, to), _)| to == "app")
        .map(|((from, _), (file, path))| format!("{from} (src/{file}: {path})"))
        .collect();
    assert!(into_app.is_empty(), "modules that import the app: {into_app:?}");
}

// The scanner itself, on small sources.

fn files(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter().map(|(p, t)| (p.to_string(), t.to_string())).collect()
}

#[test]
fn a_cycle_through_three_modules_is_named_with_its_files() {
    let f = files(&[
        ("lib.rs", "pub mod a; pub mod b; pub mod c;"),
        ("a.rs", "use crate::b::Thing;"),
        ("b/mod.rs", "mod inner;"),
        ("b/inner.rs", "fn f() { crate::c::g(); }"),
        ("c.rs", "use crate::{x, a::{self, y}};"),
    ]);
    let edges = graph(&f);
    let c = cycle(&edges).expect("a → b → c → a is a cycle");
    assert_eq!(c.len(), 4, "{c:?}");
    let text = describe(&c, &edges);
    assert!(text.contains("src/b/inner.rs names crate::c::g"), "{text}");
    assert!(text.contains("src/c.rs names crate::a"), "{text}");
}

#[test]
fn comments_strings_and_test_items_are_no_imports() {
    let f = files(&[
        ("lib.rs", "pub mod a; pub mod b;"),
        ("a.rs", "use crate::b;"),
        (
            "b.rs",
            "//! see `crate::a`\n/* crate::a::x /* nested */ crate::a::y */\n\
             const S: &str = \"crate::a::z\"; const R: &str = r#\"crate::a\"#; const C: char = '\"';\n\
             fn f<'a>(x: &'a str) {}\n#[cfg(test)]\nmod tests { use crate::a; fn t() { crate::a::f(); } }\n\
             #[cfg(test)] use crate::a::T;\n#[cfg(test)]\nmod more_tests;",
        ),
        ("b/more_tests.rs", "use crate::a::U;"),
    ]);
    let edges = graph(&f);
    assert_eq!(edges.len(), 1, "{edges:?}");
    assert_eq!(cycle(&edges), None);
    // Code that is not only for tests counts.
    let f = files(&[
        ("lib.rs", "pub mod a; pub mod b;"),
        ("a.rs", "use crate::b;"),
        ("b.rs", "#[cfg(not(test))]\nuse crate::a::T;"),
    ]);
    assert!(cycle(&graph(&f)).is_some());
}

#[test]
fn file_by_file_siblings_count_and_a_module_s_own_files_do_not() {
    let f = files(&[
        ("lib.rs", "pub mod a;"),
        ("a/mod.rs", "mod b; mod c; use b::X; fn f() { c::g(); }"),
        ("a/b.rs", "use super::c::Y; use super::Z;"),
        ("a/c.rs", "use crate::a::b::X;"),
    ]);
    let edges = graph_of(&f, Grain::File);
    let keys: Vec<_> = edges.keys().cloned().collect();
    assert_eq!(
        keys,
        vec![("a::b".into(), "a::c".into()), ("a::c".into(), "a::b".into())]
    );
    assert_eq!(
        tangles(&edges),
        vec![["a::b".to_string(), "a::c".to_string()].into_iter().collect()]
    );
    assert!(graph(&f).is_empty(), "one top-level module");
}

#[test]
fn super_and_child_paths_resolve_to_their_modules() {
    let f = files(&[
        ("lib.rs", "pub mod a; pub mod b;"),
        ("a/mod.rs", "mod kid; pub use kid::X;"),
        ("a/kid.rs", "use super::super::b::Y; use super::Z;"),
        ("b/mod.rs", "pub mod deep;"),
        ("b/deep.rs", "use super::super::a::X;"),
    ]);
    let edges = graph(&f);
    let keys: Vec<_> = edges.keys().cloned().collect();
    assert_eq!(
        keys,
        vec![("a".into(), "b".into()), ("b".into(), "a".into())],
        "a's kid imports b, b's deep imports a"
    );
    assert!(cycle(&edges).is_some());
}
