//! ARCHITECTURE.md's map, checked: every module of the application names (`crate::…`,
//! `super::…`) only rooms its row of the table may use, the rooms' arrows have no circle, and
//! no module of the three crates reaches itself again through other modules.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// A module's path inside its crate: `["db", "plans", "kept"]`; the crate root is empty.
type Module = Vec<String>;

/// Every `.rs` file under a crate's `src`, by module path (`mod.rs`, `lib.rs` and `main.rs`
/// are their folder's module).
fn modules(src: &Path) -> BTreeMap<Module, PathBuf> {
    fn walk(dir: &Path, src: &Path, out: &mut BTreeMap<Module, PathBuf>) {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .expect("read the source folder")
            .map(|e| e.expect("entry").path())
            .collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                walk(&path, src, out);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let relative = path
                    .strip_prefix(src)
                    .expect("under src")
                    .with_extension("");
                let mut module: Module = relative
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(
                    module.last().map(String::as_str),
                    Some("mod" | "lib" | "main")
                ) {
                    module.pop();
                }
                out.insert(module, path);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(src, src, &mut out);
    out
}

/// The text with comments and the insides of string literals blanked, so that a doc link or
/// an SQL string is not read as a path.
fn code_only(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let rest = |i: usize, k: usize| chars.get(i + k).copied();
        if chars[i] == '/' && rest(i, 1) == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
        } else if chars[i] == '/' && rest(i, 1) == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && rest(i, 1) == Some('*') {
                    depth += 1;
                    i += 2;
                } else if chars[i] == '*' && rest(i, 1) == Some('/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if chars[i] == 'r'
            && (rest(i, 1) == Some('"') || rest(i, 1) == Some('#'))
            && !chars
                .get(i.wrapping_sub(1))
                .is_some_and(|c| c.is_alphanumeric() || *c == '_')
        {
            // A raw string: r"…" or r#"…"#.
            let mut j = i + 1;
            let mut hashes = 0;
            while chars.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if chars.get(j) != Some(&'"') {
                out.push(chars[i]);
                i += 1;
                continue;
            }
            j += 1;
            while j < chars.len() {
                if chars[j] == '"' && (1..=hashes).all(|h| chars.get(j + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if chars[i] == '"' {
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else if chars[i] == '\'' && rest(i, 2) == Some('\'') {
            // A character literal such as '"'.
            i += 3;
            out.push_str("' '");
        } else if chars[i] == '\'' && rest(i, 1) == Some('\\') {
            i += 2;
            while i < chars.len() && chars[i] != '\'' {
                i += 1;
            }
            i += 1;
            out.push_str("' '");
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

/// Reads the path segments after `::` at `pos`: one path, or a `{…}` group of several (each
/// itself a path or a group). Returns the suffixes and where reading stopped.
fn path_tree(chars: &[char], mut pos: usize) -> (Vec<Vec<String>>, usize) {
    let skip = |chars: &[char], mut p: usize| {
        while p < chars.len() && chars[p].is_whitespace() {
            p += 1;
        }
        p
    };
    let mut prefix = Vec::new();
    loop {
        pos = skip(chars, pos);
        if chars.get(pos) == Some(&'{') {
            let mut all = Vec::new();
            pos += 1;
            loop {
                pos = skip(chars, pos);
                match chars.get(pos) {
                    Some('}') => {
                        pos += 1;
                        break;
                    }
                    Some(',') => pos += 1,
                    None => break,
                    _ => {
                        let (suffixes, end) = path_tree(chars, pos);
                        let end = end.max(pos + 1);
                        for suffix in suffixes {
                            all.push(prefix.iter().cloned().chain(suffix).collect());
                        }
                        pos = end;
                        // Skip what follows a path in a group (`as name`).
                        while pos < chars.len() && !matches!(chars[pos], ',' | '}') {
                            pos += 1;
                        }
                    }
                }
            }
            return (all, pos);
        }
        let start = pos;
        while pos < chars.len() && (chars[pos].is_alphanumeric() || chars[pos] == '_') {
            pos += 1;
        }
        if pos == start {
            return (vec![prefix], pos);
        }
        prefix.push(chars[start..pos].iter().collect());
        let after = skip(chars, pos);
        if chars.get(after) == Some(&':') && chars.get(after + 1) == Some(&':') {
            pos = after + 2;
        } else {
            return (vec![prefix], pos);
        }
    }
}

/// The modules a file of `module` names, as full module paths inside its crate (before they
/// are matched to files): every `crate::…`, `super::…` and `self::…` path.
fn named_paths(code: &str, module: &Module) -> Vec<Module> {
    let chars: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let word_start =
            i == 0 || !(chars[i - 1].is_alphanumeric() || matches!(chars[i - 1], '_' | '$' | ':'));
        let head = ["crate", "super", "self"].into_iter().find(|h| {
            let h: Vec<char> = h.chars().collect();
            chars[i..].starts_with(&h) && chars[i + h.len()..].starts_with(&[':', ':'])
        });
        match head {
            Some(head) if word_start => {
                let (suffixes, end) = path_tree(&chars, i + head.len() + 2);
                for suffix in suffixes {
                    let mut base: Module = match head {
                        "crate" => Vec::new(),
                        "self" => module.clone(),
                        _ => module[..module.len().saturating_sub(1)].to_vec(),
                    };
                    let mut suffix = suffix.as_slice();
                    while let Some(("super", rest)) =
                        suffix.split_first().map(|(s, r)| (s.as_str(), r))
                    {
                        base.pop();
                        suffix = rest;
                    }
                    base.extend(suffix.iter().cloned());
                    out.push(base);
                }
                i = end.max(i + 1);
            }
            _ => i += 1,
        }
    }
    out
}

/// The longest module of `known` that `path` starts with.
fn resolve<'a>(path: &Module, known: &'a BTreeMap<Module, PathBuf>) -> Option<&'a Module> {
    (0..=path.len())
        .rev()
        .find_map(|n| known.get_key_value(&path[..n]).map(|(k, _)| k))
}

/// Whether one module is the other or lies inside it.
fn nested(a: &Module, b: &Module) -> bool {
    a.starts_with(b) || b.starts_with(a)
}

/// Every arrow from a module to another one it names (not to its own ancestors or
/// descendants: a folder's `mod.rs` and its files are one module tree).
fn arrows(
    src: &Path,
) -> (
    BTreeMap<Module, PathBuf>,
    BTreeMap<Module, BTreeSet<Module>>,
) {
    let known = modules(src);
    let mut arrows: BTreeMap<Module, BTreeSet<Module>> = BTreeMap::new();
    for (module, path) in &known {
        let text = std::fs::read_to_string(path).expect("read a source file");
        let targets = arrows.entry(module.clone()).or_default();
        for named in named_paths(&code_only(&text), module) {
            if let Some(target) = resolve(&named, &known)
                && !nested(target, module)
            {
                targets.insert(target.clone());
            }
        }
    }
    (known, arrows)
}

/// The circles of a graph: every strongly connected group of more than one node (Tarjan).
fn circles<N: Ord + Clone>(graph: &BTreeMap<N, BTreeSet<N>>) -> Vec<Vec<N>> {
    struct Walk<'g, N> {
        graph: &'g BTreeMap<N, BTreeSet<N>>,
        index: BTreeMap<N, usize>,
        low: BTreeMap<N, usize>,
        stack: Vec<N>,
        on_stack: BTreeSet<N>,
        found: Vec<Vec<N>>,
    }
    impl<N: Ord + Clone> Walk<'_, N> {
        fn visit(&mut self, node: &N) {
            let n = self.index.len();
            self.index.insert(node.clone(), n);
            self.low.insert(node.clone(), n);
            self.stack.push(node.clone());
            self.on_stack.insert(node.clone());
            for next in self.graph.get(node).into_iter().flatten() {
                if !self.index.contains_key(next) {
                    self.visit(next);
                    let low = self.low[node].min(self.low[next]);
                    self.low.insert(node.clone(), low);
                } else if self.on_stack.contains(next) {
                    let low = self.low[node].min(self.index[next]);
                    self.low.insert(node.clone(), low);
                }
            }
            if self.low[node] == self.index[node] {
                let mut group = Vec::new();
                loop {
                    let top = self.stack.pop().expect("on the stack");
                    self.on_stack.remove(&top);
                    let done = &top == node;
                    group.push(top);
                    if done {
                        break;
                    }
                }
                if group.len() > 1 {
                    group.sort();
                    self.found.push(group);
                }
            }
        }
    }
    let mut walk = Walk {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        found: Vec::new(),
    };
    for node in graph.keys() {
        if !walk.index.contains_key(node) {
            walk.visit(node);
        }
    }
    walk.found
}

/// One row of the map's table for the application crate: the module it covers and the rooms
/// it may use (`None`: every room).
#[derive(Debug)]
struct Row {
    module: Module,
    may_use: Option<Vec<Module>>,
}

/// The rows of ARCHITECTURE.md's table that name a part of `src/`.
fn map_rows(known: &BTreeMap<Module, PathBuf>) -> Vec<Row> {
    let map = std::fs::read_to_string(Path::new(ROOT).join("ARCHITECTURE.md")).expect("the map");
    let ticked = |cell: &str| -> Vec<String> {
        cell.split('`')
            .enumerate()
            .filter(|(i, _)| i % 2 == 1)
            .map(|(_, s)| s.to_owned())
            .collect()
    };
    let mut rows = Vec::new();
    for line in map.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.trim_matches('|').split(" | ").collect();
        assert_eq!(
            cells.len(),
            3,
            "a row of the map without three cells: {line}"
        );
        for place in ticked(cells[0]) {
            let Some(inside) = place.strip_prefix("src/") else {
                continue;
            };
            let module: Module = inside
                .trim_end_matches('/')
                .trim_end_matches(".rs")
                .split('/')
                .map(str::to_owned)
                .collect();
            assert!(
                known.contains_key(&module),
                "the map names {place}, which is not there"
            );
            let may_use = (!cells[2].contains("every room")).then(|| {
                ticked(cells[2])
                    .into_iter()
                    .map(|room| room.split("::").map(str::to_owned).collect::<Module>())
                    .filter(|room| known.contains_key(room))
                    .collect()
            });
            rows.push(Row { module, may_use });
        }
    }
    rows
}

/// The row that covers `module`: the one of the longest module it lies in.
fn row_of<'r>(module: &Module, rows: &'r [Row]) -> Option<&'r Row> {
    rows.iter()
        .filter(|r| module.starts_with(&r.module))
        .max_by_key(|r| r.module.len())
}

#[test]
fn every_module_uses_only_what_its_row_of_the_map_allows_and_the_rooms_make_no_circle() {
    let (known, arrows) = arrows(&Path::new(ROOT).join("src"));
    let rows = map_rows(&known);
    let mut problems = Vec::new();
    let mut rooms: BTreeMap<Module, BTreeSet<Module>> = BTreeMap::new();
    for (module, targets) in &arrows {
        if module.is_empty() || module == &["main".to_owned()] {
            continue; // lib.rs and main.rs only declare the rooms.
        }
        let Some(row) = row_of(module, &rows) else {
            problems.push(format!("src/{} has no row in the map", module.join("/")));
            continue;
        };
        rooms.entry(row.module.clone()).or_default();
        for target in targets {
            let Some(target_row) = row_of(target, &rows) else {
                continue;
            };
            if target_row.module == row.module {
                continue;
            }
            rooms
                .entry(row.module.clone())
                .or_default()
                .insert(target_row.module.clone());
            let allowed = row
                .may_use
                .as_ref()
                .is_none_or(|may| may.iter().any(|room| target_row.module.starts_with(room)));
            if !allowed {
                problems.push(format!(
                    "{} uses `{}`, which its row (`{}`) does not list",
                    known[module]
                        .strip_prefix(ROOT)
                        .unwrap_or(&known[module])
                        .display(),
                    target.join("::"),
                    row.module.join("::")
                ));
            }
        }
    }
    for circle in circles(&rooms) {
        let names: Vec<String> = circle.iter().map(|m| m.join("::")).collect();
        problems.push(format!("the rooms {} make a circle", names.join(", ")));
    }
    assert!(
        problems.is_empty(),
        "the map is not true:\n{}",
        problems.join("\n")
    );
}

#[test]
fn no_module_of_the_three_crates_reaches_itself_again_through_others() {
    let mut problems = Vec::new();
    for src in ["src", "importers/src", "sim/src"] {
        let (_, arrows) = arrows(&Path::new(ROOT).join(src));
        for circle in circles(&arrows) {
            let names: Vec<String> = circle
                .iter()
                .map(|m| format!("{src}/{}", m.join("/")))
                .collect();
            problems.push(names.join(" ↔ "));
        }
    }
    assert!(
        problems.is_empty(),
        "modules in a circle:\n{}",
        problems.join("\n")
    );
}

#[test]
fn the_domain_names_no_outer_layer() {
    let (known, arrows) = arrows(&Path::new(ROOT).join("src"));
    let domain: [&[&str]; 7] = [
        &["workforce"],
        &["pay"],
        &["planning"],
        &["sample_data"],
        &["team", "split"],
        &["team", "field_plan"],
        &["team", "transport"],
    ];
    let outer = ["charts", "db", "web", "cli", "jobs"];
    let mut problems = Vec::new();
    for (module, targets) in &arrows {
        let is_domain = module == &["team".to_owned()]
            || domain.iter().any(|d| {
                module.len() >= d.len() && module.iter().zip(d.iter()).all(|(a, b)| a == b)
            });
        if !is_domain {
            continue;
        }
        for target in targets.iter().filter(|t| outer.contains(&t[0].as_str())) {
            problems.push(format!(
                "{} names {}",
                known[module].display(),
                target.join("::")
            ));
        }
        let text = std::fs::read_to_string(&known[module]).expect("read");
        for layer in ["axum", "sqlx", "tokio"] {
            if code_only(&text).contains(&format!("{layer}::")) {
                problems.push(format!("{} names {layer}", known[module].display()));
            }
        }
    }
    assert!(
        problems.is_empty(),
        "the domain reaches up:\n{}",
        problems.join("\n")
    );
}

#[test]
fn the_path_reader_finds_groups_supers_and_ignores_comments_and_strings() {
    let module: Module = vec!["web".into(), "team".into(), "api".into()];
    let code = code_only(
        "use crate::db::{plans::{self, KeptState}, teams};\n\
         // crate::cli::nothing\n\
         let s = \"crate::charts::no\";\n\
         use super::super::auth::User; $crate::ignored::x; self::inner::f();\n",
    );
    let named = named_paths(&code, &module);
    let strings: Vec<String> = named.iter().map(|m| m.join("::")).collect();
    assert_eq!(
        strings,
        [
            "db::plans::self",
            "db::plans::KeptState",
            "db::teams",
            "web::auth::User",
            "web::team::api::inner::f"
        ]
    );
}
