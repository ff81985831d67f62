//! docs/lecture.md, the walk through the lecture: every `baft` command on
//! the page runs and writes a picture, and every picture the page shows is
//! one of them (so the page and the pictures cannot drift apart).

use std::path::{Path, PathBuf};
use std::process::Command;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

#[test]
fn every_command_of_the_lecture_walk_makes_its_picture() {
    let page = std::fs::read_to_string(repo().join("docs/lecture.md")).unwrap();
    let commands: Vec<&str> = page.lines().filter(|l| l.starts_with("baft ")).collect();
    assert!(commands.len() >= 30, "{} commands", commands.len());
    let dir = tempfile::tempdir().unwrap();
    let mut made = Vec::new();
    for line in &commands {
        let mut words: Vec<String> = line.split_whitespace().skip(1).map(String::from).collect();
        // Written to a scratch directory instead of docs/images.
        let o = words
            .iter()
            .position(|w| w == "-o")
            .unwrap_or_else(|| panic!("`{line}` names no output"));
        let name = words[o + 1]
            .strip_prefix("docs/images/")
            .unwrap_or_else(|| panic!("`{line}` writes outside docs/images"))
            .to_string();
        let out = dir.path().join(&name);
        words[o + 1] = out.to_str().unwrap().into();
        let run = Command::new(env!("CARGO_BIN_EXE_baft"))
            .args(&words)
            .current_dir(repo())
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "`{line}`: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        let image = image::open(&out).unwrap_or_else(|e| panic!("`{line}`: {e}"));
        assert!(image.width() >= 64 && image.height() >= 64, "`{line}`");
        made.push(name);
    }
    // Every picture shown is made by a command above, and is in the repo.
    let mut shown = 0;
    for part in page.split("](images/").skip(1) {
        let name = &part[..part.find(')').unwrap()];
        assert!(
            made.iter().any(|m| m == name),
            "{name} is shown but no command makes it"
        );
        assert!(
            repo().join("docs/images").join(name).is_file(),
            "docs/images/{name} is missing"
        );
        shown += 1;
    }
    assert_eq!(
        shown,
        made.len(),
        "a picture made is not shown, or one twice"
    );
}
