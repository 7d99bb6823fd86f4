//! Reading the documentation's Markdown as `tests/readme.rs` needs it: the
//! fenced blocks with their language and the headings they sit under, the
//! commands of a `sh` block with the output lines promised under each, the
//! links, and the anchors GitHub gives headings. A small hand parser: the
//! pages use a handful of constructs, and a Markdown crate would still leave
//! the commands and the promised output to parse by hand.

use std::path::{Path, PathBuf};

/// One fenced block of a page.
#[derive(Debug)]
pub struct Block {
    /// The fence's info string (`sh`, `python`, `toml`, or empty).
    pub lang: String,
    /// The 1-based line of the opening fence.
    pub line: usize,
    /// The block's lines, each with its 1-based line number.
    pub body: Vec<(usize, String)>,
    /// The titles of the headings the block sits under, outermost first.
    pub headings: Vec<String>,
}

/// One command of a `sh` block and the output it promises.
#[derive(Debug)]
pub struct Shown {
    pub line: usize,
    pub command: String,
    pub expect: Vec<String>,
}

/// Runs of whitespace collapsed to one space, trimmed.
pub fn squash(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// A heading line's level and title (`## A b` is (2, "A b")), outside blocks.
fn heading(line: &str) -> Option<(usize, &str)> {
    let level = line.chars().take_while(|c| *c == '#').count();
    let title = line[level..].strip_prefix(' ')?;
    (1..=6).contains(&level).then_some((level, title.trim()))
}

/// Every fenced block of `text`, with the headings in effect where it opens.
pub fn blocks(text: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut stack: Vec<(usize, String)> = Vec::new();
    let mut open: Option<Block> = None;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim_end();
        if let Some(info) = line.strip_prefix("```") {
            match open.take() {
                Some(b) => out.push(b),
                None => {
                    open = Some(Block {
                        lang: info.trim().to_string(),
                        line: i + 1,
                        body: Vec::new(),
                        headings: stack.iter().map(|(_, t)| t.clone()).collect(),
                    })
                }
            }
            continue;
        }
        if let Some(b) = open.as_mut() {
            b.body.push((i + 1, line.to_string()));
        } else if let Some((level, title)) = heading(line) {
            stack.retain(|(l, _)| *l < level);
            stack.push((level, title.to_string()));
        }
    }
    out
}

/// A `sh` block's commands (a trailing `\` continues a line), each with the
/// lines right under it that start with `#` (its promised output). A `#`
/// line after a blank line is a comment, not output.
pub fn commands(block: &Block) -> Vec<Shown> {
    let mut out: Vec<Shown> = Vec::new();
    let (mut after_command, mut pending, mut first) = (false, String::new(), 0);
    for (n, line) in &block.body {
        if let Some(comment) = line.trim_start().strip_prefix('#') {
            if after_command && let Some(last) = out.last_mut() {
                last.expect.push(squash(comment));
            }
            continue;
        }
        if line.trim().is_empty() {
            after_command = false;
            continue;
        }
        if pending.is_empty() {
            first = *n;
        }
        pending.push_str(line.trim());
        if let Some(head) = pending.strip_suffix('\\') {
            pending = format!("{} ", head.trim_end());
            continue;
        }
        out.push(Shown {
            line: first,
            command: squash(&pending),
            expect: Vec::new(),
        });
        pending.clear();
        after_command = true;
    }
    out
}

/// The anchor GitHub gives a heading: lower case, letters, digits, `-`,
/// `_` and spaces kept, spaces made `-`.
pub fn slug(title: &str) -> String {
    title
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// Every anchor of a page: its headings' slugs, a repeated one as GitHub
/// numbers it (`-1`, `-2`, …).
pub fn anchors(text: &str) -> Vec<String> {
    let (mut out, mut bases) = (Vec::new(), Vec::<String>::new());
    let mut in_block = false;
    for line in text.lines() {
        if line.starts_with("```") {
            in_block = !in_block;
            continue;
        }
        if in_block {
            continue;
        }
        if let Some((_, title)) = heading(line) {
            let base = slug(title);
            let n = bases.iter().filter(|b| **b == base).count();
            out.push(if n == 0 {
                base.clone()
            } else {
                format!("{base}-{n}")
            });
            bases.push(base);
        }
    }
    out
}

/// Every Markdown link and image target of `text` outside fenced blocks and
/// inline code, with its 1-based line: `[a](target)` gives `target`.
pub fn links(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut in_block = false;
    for (i, line) in text.lines().enumerate() {
        if line.starts_with("```") {
            in_block = !in_block;
            continue;
        }
        if in_block {
            continue;
        }
        // Inline code spans are dropped (their text is not a link).
        let prose: String = line
            .split('`')
            .enumerate()
            .filter(|(k, _)| k % 2 == 0)
            .map(|(_, s)| s)
            .collect::<Vec<_>>()
            .join(" ");
        let mut rest = prose.as_str();
        while let Some(at) = rest.find("](") {
            let tail = &rest[at + 2..];
            let Some(end) = tail.find(')') else { break };
            out.push((i + 1, tail[..end].trim().to_string()));
            rest = &tail[end..];
        }
    }
    out
}

/// The Markdown files below `dir`, sorted, as paths relative to `root`.
pub fn markdown_below(root: &Path, dir: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![root.join(dir)];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path: PathBuf = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                let rel = path.strip_prefix(root).unwrap();
                out.push(rel.to_string_lossy().replace('\\', "/"));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn the_parser_reads_commands_continuations_and_promised_output() {
    let text = "x\n```sh\n# what it is\nmcone a \\\n   b\n# out 1\n#   out   2\n\nmcone c\n```\n```toml\nmcone no\n```\n";
    let b = blocks(text);
    assert_eq!(b.len(), 2);
    assert_eq!((b[0].lang.as_str(), b[1].lang.as_str()), ("sh", "toml"));
    let s = commands(&b[0]);
    assert_eq!(s.len(), 2);
    assert_eq!((s[0].line, s[0].command.as_str()), (4, "mcone a b"));
    assert_eq!(s[0].expect, ["out 1", "out 2"]);
    assert_eq!(s[1].command, "mcone c");
    assert!(s[1].expect.is_empty());
}

#[test]
fn blocks_know_their_headings_and_links_their_targets() {
    let text = "# T\n## A\n```sh\nx\n```\n### B\n```python\ny\n```\n## C `c`\n```sh\nz\n```\nSee [a](x.md#a-b), `[no](code)` and ![p](p.png).\n";
    let b = blocks(text);
    assert_eq!(b[0].headings, ["T", "A"]);
    assert_eq!(b[1].headings, ["T", "A", "B"]);
    assert_eq!(b[2].headings, ["T", "C `c`"]);
    assert_eq!(
        links(text),
        [(14, "x.md#a-b".to_string()), (14, "p.png".to_string())]
    );
    assert_eq!(anchors(text), ["t", "a", "b", "c-c"]);
    assert_eq!(anchors("## A\n## A\n## A\n"), ["a", "a-1", "a-2"]);
    assert_eq!(
        slug("Core cones — 2026-12-15 (exact, §3.7)"),
        "core-cones--2026-12-15-exact-37"
    );
    assert_eq!(
        slug("6. `mcone` command-line contract"),
        "6-mcone-command-line-contract"
    );
}
