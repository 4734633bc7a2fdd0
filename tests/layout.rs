//! The crate layout docs/ARCHITECTURE.md describes, checked from the sources: the runtime
//! never names the tools, and within each crate no module imports one that imports it back
//! (directly or around a longer loop), at the top level and among each folder's siblings.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// A file's text without its unit tests (they sit in a trailing `mod tests`, and a test may
/// use whatever it checks against without making a cycle in what the library loads).
fn library_text(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

/// Module names that follow `prefix` in `text` (`crate::scene` gives "scene").
fn names_after(text: &str, prefix: &str) -> BTreeSet<String> {
    text.match_indices(prefix)
        .filter(|(i, _)| !text[..*i].ends_with(|c: char| c.is_alphanumeric() || c == '_'))
        .map(|(i, _)| text[i + prefix.len()..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect::<String>())
        .filter(|n| !n.is_empty())
        .collect()
}

/// The module a file belongs to at `depth` below `src` (`src/nn/psi.rs` at 0 is "nn", at 1 "psi").
fn module_at(src: &Path, path: &Path, depth: usize) -> Option<String> {
    let rel = path.strip_prefix(src).unwrap();
    let parts: Vec<String> = rel.iter().map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string()).collect();
    let name = parts.get(depth)?.clone();
    (name != "mod" && name != "lib" && name != "main").then_some(name)
}

/// A cycle in `graph`, if there is one, as the modules around it.
fn find_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(n: &str, g: &BTreeMap<String, BTreeSet<String>>, state: &mut BTreeMap<String, u8>, stack: &mut Vec<String>) -> Option<Vec<String>> {
        state.insert(n.to_string(), 1);
        stack.push(n.to_string());
        for m in g.get(n).into_iter().flatten() {
            match state.get(m.as_str()).copied().unwrap_or(0) {
                1 => {
                    let start = stack.iter().position(|s| s == m).unwrap();
                    return Some(stack[start..].iter().cloned().chain([m.clone()]).collect());
                }
                0 if g.contains_key(m) => {
                    if let Some(c) = visit(m, g, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    graph.keys().find_map(|n| if state.contains_key(n) { None } else { visit(n, graph, &mut state, &mut Vec::new()) })
}

/// Import cycles among a crate's top-level modules and among each folder's sibling files.
fn cycles(src: &Path) -> Vec<Vec<String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    files.retain(|f| !f.strip_prefix(src).unwrap().starts_with("bin"));
    let mut found = Vec::new();
    // Top level: module A uses `crate::B`.
    let mut top: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &files {
        if let Some(m) = module_at(src, f, 0) {
            let deps = names_after(&library_text(f), "crate::");
            top.entry(m.clone()).or_default().extend(deps.into_iter().filter(|d| *d != m));
        }
    }
    found.extend(find_cycle(&top));
    // Siblings in one folder: `super::B` or `crate::folder::B` from a file of that folder.
    let folders: BTreeSet<PathBuf> = files.iter().filter_map(|f| f.parent().map(Path::to_path_buf)).filter(|d| d != src).collect();
    for dir in folders {
        let folder = dir.strip_prefix(src).unwrap().to_string_lossy().replace('/', "::");
        let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        for f in files.iter().filter(|f| f.parent() == Some(dir.as_path())) {
            let name = f.file_stem().unwrap().to_string_lossy().to_string();
            if name == "mod" {
                continue;
            }
            let text = library_text(f);
            let mut deps = names_after(&text, "super::");
            deps.extend(names_after(&text, &format!("crate::{folder}::")));
            let siblings: Vec<String> = deps.into_iter().filter(|d| *d != name && dir.join(format!("{d}.rs")).is_file()).collect();
            graph.entry(name).or_default().extend(siblings);
        }
        found.extend(find_cycle(&graph).map(|c| c.into_iter().map(|m| format!("{folder}::{m}")).collect()));
    }
    found
}

#[test]
fn no_module_imports_one_that_imports_it_back() {
    for src in [root().join("src"), root().join("tools/src")] {
        let c = cycles(&src);
        assert!(c.is_empty(), "import cycles in {}: {c:?}", src.display());
    }
}

#[test]
fn the_cycle_check_finds_a_cycle() {
    let g: BTreeMap<String, BTreeSet<String>> = [("a", vec!["b"]), ("b", vec!["c"]), ("c", vec!["a"]), ("d", vec!["a"])]
        .iter()
        .map(|(k, v)| (k.to_string(), v.iter().map(|s| s.to_string()).collect()))
        .collect();
    assert_eq!(find_cycle(&g), Some(vec!["a".into(), "b".into(), "c".into(), "a".into()]));
    let dag: BTreeMap<String, BTreeSet<String>> =
        [("a", vec!["b"]), ("b", vec![])].iter().map(|(k, v)| (k.to_string(), v.iter().map(|s| s.to_string()).collect())).collect();
    assert_eq!(find_cycle(&dag), None);
}

#[test]
fn the_runtime_never_names_the_tools() {
    let mut files = Vec::new();
    rust_files(&root().join("src"), &mut files);
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        assert!(!text.contains("cinecam_tools"), "{} names the tools crate; the runtime must stand alone", f.display());
    }
    let manifest = std::fs::read_to_string(root().join("Cargo.toml")).unwrap();
    let deps = &manifest[manifest.find("\n[dependencies]").unwrap()..];
    let deps = &deps[..deps[1..].find("\n[").map_or(deps.len(), |i| i + 1)];
    for tool in ["clap", "tiny-skia", "gif", "indicatif", "cinecam-tools"] {
        assert!(!deps.contains(tool), "the runtime depends on {tool}; tools' dependencies belong in tools/Cargo.toml");
    }
}
