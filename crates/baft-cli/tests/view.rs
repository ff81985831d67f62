//! `baft view` end to end. Without a display it must fail with one
//! sentence; with one (`DISPLAY` set, e.g. under Xvfb, see docs/viewer.md)
//! it opens a window, animates a few frames and quits by itself, and, where
//! `xdotool` is installed, its keys pause it and change its spin: the frame
//! it saves is the scene rendered at the frame and spin the keys asked for,
//! and (with ImageMagick's `import`) the window shows exactly that frame.
//! Without a display these tests print that they were skipped: the window's
//! logic is tested headlessly in `src/view.rs`.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use baft::Renderer;
use baft::scene::{RenderOptions, Scene};

/// One window at a time: the keyboard goes to the focused one.
static DISPLAY_LOCK: Mutex<()> = Mutex::new(());

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn view() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_baft"));
    command.arg("view").current_dir(repo());
    command
}

/// Runs `command`, killing it if it takes longer than `limit`.
fn run_with_timeout(mut command: Command, limit: Duration) -> Output {
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("baft starts");
    let start = Instant::now();
    while child.try_wait().expect("waitable").is_none() {
        if start.elapsed() > limit {
            child.kill().expect("killable");
            panic!("baft view did not quit within {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    child.wait_with_output().expect("output")
}

fn one_sentence(output: &Output) -> String {
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!output.status.success(), "expected failure: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "one sentence: {stderr}");
    stderr
}

#[test]
fn without_a_display_it_says_so_in_one_sentence() {
    let mut command = view();
    command
        .arg("examples/textbook-cube.toml")
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET");
    let output = run_with_timeout(command, Duration::from_secs(60));
    let stderr = one_sentence(&output);
    assert!(
        stderr.starts_with("baft: cannot open a window: ") && stderr.contains("(is DISPLAY set?)"),
        "{stderr}"
    );
}

#[test]
fn bad_input_is_one_sentence_before_any_window() {
    for args in [
        vec!["examples/no-such-scene.toml"],
        vec!["examples/textbook-cube.toml", "--frames", "0"],
        vec!["examples/textbook-cube.toml", "--size", "0x10"],
        vec!["examples/textbook-cube.toml", "--save-dir", "no/such/dir"],
    ] {
        let mut command = view();
        command.args(&args).env_remove("DISPLAY");
        let output = run_with_timeout(command, Duration::from_secs(60));
        let stderr = one_sentence(&output);
        assert!(
            !stderr.contains("cannot open a window"),
            "{args:?}: {stderr}"
        );
    }
}

fn have_display(test: &str) -> bool {
    let set = std::env::var_os("DISPLAY").is_some_and(|d| !d.is_empty());
    if !set {
        eprintln!("{test}: skipped, DISPLAY is not set (run under Xvfb, see docs/viewer.md)");
    }
    set
}

fn have_tool(test: &str, tool: &str, version_flag: &str) -> bool {
    let found = Command::new(tool)
        .arg(version_flag)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !found {
        eprintln!("{test}: skipped, {tool} is not installed");
    }
    found
}

#[test]
fn with_a_display_it_shows_three_frames_and_quits() {
    if !have_display("with_a_display_it_shows_three_frames_and_quits") {
        return;
    }
    let _lock = DISPLAY_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let mut command = view();
    command.args([
        "examples/textbook-cube.toml",
        "--frames",
        "3",
        "--size",
        "160x120",
    ]);
    let output = run_with_timeout(command, Duration::from_secs(120));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "baft view failed: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

/// Runs xdotool; its standard output, trimmed.
fn xdotool(args: &[&str]) -> String {
    let output = Command::new("xdotool")
        .args(args)
        .output()
        .expect("xdotool runs");
    assert!(output.status.success(), "xdotool {args:?}: {:?}", output);
    String::from_utf8_lossy(&output.stdout).trim().to_string()
}

/// Polls `f` until it gives a value, for at most 30 s.
fn wait_for<T>(what: &str, mut f: impl FnMut() -> Option<T>) -> T {
    let start = Instant::now();
    loop {
        if let Some(v) = f() {
            return v;
        }
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "waited 30 s for {what}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The frame number in a title "scene — paused — frame N — speed …".
fn paused_frame(title: &str) -> Option<u64> {
    let rest = title.split_once(" — paused — frame ")?.1;
    rest.split_once(' ')?.0.parse().ok()
}

/// Kills the viewer if the test fails before it quits.
struct Viewer(Child);

impl Drop for Viewer {
    fn drop(&mut self) {
        if self.0.try_wait().ok().flatten().is_none() {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }
}

#[test]
fn with_a_display_the_keys_pause_and_spin_the_cube() {
    let test = "with_a_display_the_keys_pause_and_spin_the_cube";
    if !have_display(test) || !have_tool(test, "xdotool", "version") {
        return;
    }
    let _lock = DISPLAY_LOCK.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("a temporary directory");
    let size = (160, 120);
    let mut viewer = Viewer(
        view()
            .args([
                "examples/textbook-cube.toml",
                "--size",
                "160x120",
                "--save-dir",
            ])
            .arg(dir.path())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("baft view starts"),
    );
    let pid = viewer.0.id().to_string();
    let window = wait_for("the window", || {
        let out = Command::new("xdotool")
            .args(["search", "--pid", &pid, "--name", "textbook-cube"])
            .output()
            .ok()?;
        let text = String::from_utf8_lossy(&out.stdout);
        text.lines().next().map(str::to_string)
    });
    // Without a window manager the keyboard goes where the focus is set.
    xdotool(&["windowfocus", "--sync", &window]);
    let title = || xdotool(&["getwindowname", &window]);

    // Space pauses: the frame counter stops.
    xdotool(&["key", "space"]);
    let paused_at = wait_for("the pause", || paused_frame(&title()));
    std::thread::sleep(Duration::from_millis(300));
    assert_eq!(paused_frame(&title()), Some(paused_at), "{}", title());

    // Up once, right three times: x speed −1, y speed +3 °/frame.
    xdotool(&["key", "Up", "Right", "Right", "Right"]);
    wait_for("the speeds", || {
        title().contains("speed x -1 y 3 ").then_some(())
    });
    // Run for half a second, pause again.
    xdotool(&["key", "space"]);
    wait_for("the run", || paused_frame(&title()).is_none().then_some(()));
    std::thread::sleep(Duration::from_millis(500));
    xdotool(&["key", "space"]);
    let frame = wait_for("the second pause", || paused_frame(&title()));
    assert!(frame > paused_at, "{frame} ≤ {paused_at}");

    // s saves the frame shown.
    let saved = dir.path().join(format!("baft-frame-{frame:04}.png"));
    xdotool(&["key", "s"]);
    wait_for("the saved frame", || image::open(&saved).ok().map(|_| ()));
    let shown = image::open(&saved).expect("decodes").to_rgb8();
    assert_eq!(shown.dimensions(), size);

    // The window shows exactly that frame (24-bit Xvfb: no dithering).
    if have_tool(test, "import", "-version") {
        let shot = dir.path().join("window.png");
        let status = Command::new("import")
            .args(["-window", &window])
            .arg(&shot)
            .status()
            .expect("import runs");
        assert!(status.success());
        let screen = image::open(&shot).expect("decodes").to_rgb8();
        assert_eq!(screen.dimensions(), size);
        assert!(screen == shown, "the window does not show the saved frame");
    }

    // q quits.
    xdotool(&["key", "q"]);
    let status = wait_for("the exit", || viewer.0.try_wait().expect("waitable"));
    assert!(status.success());

    // The spin the keys asked for: the angles grew by the speeds on each of
    // the frames after the first pause.
    let spun = (frame - paused_at) as f64;
    let scene = Scene::load(&repo().join("examples/textbook-cube.toml")).expect("loads");
    let renderer = Renderer::new(1).expect("a renderer");
    let render = |spin: [f64; 2]| {
        let target = scene
            .render(
                &RenderOptions {
                    size: Some(size),
                    frame: frame as f64,
                    spin,
                    ..RenderOptions::default()
                },
                &renderer,
            )
            .expect("renders");
        target
            .pixels()
            .iter()
            .flat_map(|p| [p[0], p[1], p[2]])
            .collect::<Vec<u8>>()
    };
    let want = render([(-spun).rem_euclid(360.0), (3.0 * spun).rem_euclid(360.0)]);
    assert!(
        shown.as_raw() == &want,
        "frame {frame} is not spun by (−{spun}°, {}°)",
        3.0 * spun
    );
    assert!(
        shown.as_raw() != &render([0.0; 2]),
        "the keys did not spin it"
    );
}
