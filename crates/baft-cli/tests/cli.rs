//! The `baft` command end to end: it renders, and bad input gets one clear
//! sentence, a non-zero exit, no panic, and leaves an existing output file
//! untouched.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn baft(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_baft"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("baft runs")
}

/// A scratch directory holding `scene.toml` with `text`, and an existing
/// `out.png` that a failing run must leave alone.
struct Case {
    dir: tempfile::TempDir,
}

const OLD_OUTPUT: &[u8] = b"an existing file that must survive";

impl Case {
    fn new(text: &str) -> Case {
        let dir = tempfile::tempdir().expect("a temporary directory");
        std::fs::write(dir.path().join("scene.toml"), text).expect("writable");
        std::fs::write(dir.path().join("out.png"), OLD_OUTPUT).expect("writable");
        Case { dir }
    }

    fn path(&self, name: &str) -> String {
        self.dir.path().join(name).to_string_lossy().into_owned()
    }

    /// Renders the scene, expecting failure; returns the message.
    fn fails(&self, extra: &[&str]) -> String {
        let (scene, out) = (self.path("scene.toml"), self.path("out.png"));
        let mut args = vec!["render", scene.as_str(), "-o", out.as_str()];
        args.extend_from_slice(extra);
        let output = baft(&args);
        let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
        assert!(!output.status.success(), "expected failure, got success");
        assert!(matches!(output.status.code(), Some(1 | 2)), "{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "one sentence: {stderr}");
        assert_eq!(
            std::fs::read(self.path("out.png")).expect("still there"),
            OLD_OUTPUT,
            "the old output was clobbered"
        );
        let leftovers = std::fs::read_dir(self.dir.path())
            .expect("listable")
            .filter(|e| {
                let name = e.as_ref().expect("an entry").file_name();
                name.to_string_lossy().ends_with(".tmp")
            })
            .count();
        assert_eq!(leftovers, 0, "no temporary files are left behind");
        stderr
    }
}

/// A valid scene with one textured quad; `{tex}` and `{pos}` are replaced.
const QUAD: &str = r#"
[output]
size = [32, 32]

[textures.t]
TEX

[[objects]]
texture = "t"

[[objects.blocks]]
primitive = "quads"
vertices = [
    { texcoord = [0.0, 0.0], position = POS },
    { texcoord = [1.0, 0.0], position = [1.0, -1.0] },
    { texcoord = [1.0, 1.0], position = [1.0, 1.0] },
    { texcoord = [0.0, 1.0], position = [-1.0, 1.0] },
]
"#;

fn quad(tex: &str, pos: &str) -> String {
    QUAD.replace("TEX", tex).replace("POS", pos)
}

fn good_quad() -> String {
    quad(r#"procedural = "checkerboard""#, "[-1.0, -1.0]")
}

#[test]
fn renders_the_textbook_cube() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("cube.png");
    let o = baft(&[
        "render",
        "examples/textbook-cube.toml",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (640, 480));
    // The background is white and the cube is not.
    assert_eq!(img.get_pixel(0, 0).0, [255, 255, 255]);
    assert_ne!(img.get_pixel(320, 240).0, [255, 255, 255]);
}

#[test]
fn size_frame_and_time_select_what_is_rendered() {
    let dir = tempfile::tempdir().unwrap();
    let render = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec![
            "render",
            "examples/textbook-cube.toml",
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let o = baft(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        image::open(&out).unwrap().to_rgb8()
    };
    let small = render("small.png", &["--size", "160x120"]);
    assert_eq!(small.dimensions(), (160, 120));
    let f0 = render("f0.png", &["--size", "160x120", "--frame", "0"]);
    let f30 = render("f30.png", &["--size", "160x120", "--frame", "30"]);
    let t1 = render(
        "t1.png",
        &["--size", "160x120", "--time", "1", "--threads", "1"],
    );
    assert_eq!(small, f0);
    assert_ne!(f0, f30, "the cube turns between frames");
    assert_eq!(f30, t1, "1 s at 30 fps is frame 30");
}

#[test]
fn a_missing_image_names_the_file_line_and_key() {
    let case = Case::new(&quad(r#"file = "no-such.png""#, "[-1.0, -1.0]"));
    let msg = case.fails(&[]);
    assert!(
        msg.contains("scene.toml, line 6, key `textures.t.file`"),
        "{msg}"
    );
    assert!(
        msg.contains("no-such.png") && msg.contains("no such file"),
        "{msg}"
    );
}

#[test]
fn a_corrupt_image_is_an_error() {
    let case = Case::new(&quad(r#"file = "broken.png""#, "[-1.0, -1.0]"));
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.extend_from_slice(b"this is not the rest of a PNG file");
    std::fs::write(case.path("broken.png"), png).unwrap();
    let msg = case.fails(&[]);
    assert!(
        msg.contains("broken.png") && msg.contains("cannot be decoded"),
        "{msg}"
    );
    // No image at all, under an image's name.
    std::fs::write(case.path("broken.png"), b"hello").unwrap();
    let msg = case.fails(&[]);
    assert!(msg.contains("is not an image"), "{msg}");
}

#[test]
fn an_unknown_key_names_its_line() {
    let text = good_quad().replace("[output]\n", "[output]\nsise = [3, 4]\n");
    let msg = Case::new(&text).fails(&[]);
    assert!(msg.contains("line 3"), "{msg}");
    assert!(msg.contains("unknown key `sise`"), "{msg}");
}

#[test]
fn a_wrong_type_names_its_line_and_key() {
    let text = good_quad().replace("size = [32, 32]", "size = \"big\"");
    let msg = Case::new(&text).fails(&[]);
    assert!(
        msg.contains("line 3") && msg.contains("output.size"),
        "{msg}"
    );
}

#[test]
fn an_unknown_name_lists_the_valid_ones() {
    let text = good_quad().replace("[[objects]]\n", "[[objects]]\ntexture_env = \"decals\"\n");
    let msg = Case::new(&text).fails(&[]);
    assert!(msg.contains("objects[0].texture_env"), "{msg}");
    assert!(
        msg.contains("replace, modulate, decal, blend, add"),
        "{msg}"
    );
    let text = good_quad().replace("texture = \"t\"", "texture = \"q\"");
    let msg = Case::new(&text).fails(&[]);
    assert!(msg.contains("no texture named `q` (defined: t)"), "{msg}");
}

#[test]
fn nan_coordinates_are_refused() {
    let msg = Case::new(&quad(r#"procedural = "checkerboard""#, "[nan, -1.0]")).fails(&[]);
    assert!(
        msg.contains("objects[0].blocks[0].vertices[0].position[0]"),
        "{msg}"
    );
    assert!(msg.contains("finite"), "{msg}");
    let msg = Case::new(&quad(r#"procedural = "checkerboard""#, "[-1.0, inf]")).fails(&[]);
    assert!(msg.contains("position[1]"), "{msg}");
}

#[test]
fn zero_and_absurd_sizes_are_refused() {
    let case = Case::new(&good_quad());
    for size in ["0x10", "100000x100000", "640", "axb"] {
        let msg = case.fails(&["--size", size]);
        assert!(msg.contains(size), "{msg}");
    }
    let msg = Case::new(&good_quad().replace("[32, 32]", "[100000, 100000]")).fails(&[]);
    assert!(
        msg.contains("output.size") && msg.contains("larger"),
        "{msg}"
    );
    let msg = Case::new(&good_quad().replace("[32, 32]", "[0, 32]")).fails(&[]);
    assert!(msg.contains("output.size"), "{msg}");
}

#[test]
fn an_absurd_thread_count_is_an_error() {
    let msg = Case::new(&good_quad()).fails(&["--threads", "100000"]);
    assert!(msg.contains("100000 threads"), "{msg}");
}

#[test]
fn an_empty_scene_is_an_error() {
    let msg = Case::new("").fails(&[]);
    assert!(msg.contains("no objects"), "{msg}");
    let msg = Case::new("[output]\nsize = [8, 8]\n").fails(&[]);
    assert!(msg.contains("no objects"), "{msg}");
    let msg = Case::new("[[objects]]\n").fails(&[]);
    assert!(msg.contains("needs one of cube, blocks, mesh"), "{msg}");
}

#[test]
fn a_missing_scene_and_a_bad_output_name_are_errors() {
    let case = Case::new(&good_quad());
    let msg = {
        let out = case.path("out.png");
        let o = baft(&["render", "no/such/scene.toml", "-o", &out]);
        assert_eq!(o.status.code(), Some(1));
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    assert!(msg.contains("no/such/scene.toml"), "{msg}");
    let scene = case.path("scene.toml");
    let o = baft(&["render", &scene, "-o", &case.path("out.jpg")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("PNG"));
    // An output in a directory that does not exist.
    let o = baft(&["render", &scene, "-o", &case.path("missing/out.png")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
}

#[test]
fn a_successful_render_replaces_the_old_output() {
    let case = Case::new(&good_quad());
    let (scene, out) = (case.path("scene.toml"), case.path("out.png"));
    let o = baft(&["render", &scene, "-o", &out]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (32, 32));
}

/// A scene drawing `mesh` (a file in the case's directory).
fn mesh_scene(mesh: &str) -> String {
    format!("[output]\nsize = [32, 32]\n\n[[objects]]\nmesh = \"{mesh}\"\n")
}

#[test]
fn a_malformed_obj_line_is_named() {
    let case = Case::new(&mesh_scene("bad.obj"));
    std::fs::write(
        case.path("bad.obj"),
        "v 0 0 0\nv 1 0 0\nv 1 one 0\nf 1 2 3\n",
    )
    .unwrap();
    let msg = case.fails(&[]);
    assert!(msg.contains("bad.obj, line 3"), "{msg}");
    assert!(
        msg.contains("scene.toml, line 5, key `objects[0].mesh`"),
        "{msg}"
    );
}

#[test]
fn an_obj_index_out_of_range_is_named() {
    let case = Case::new(&mesh_scene("far.obj"));
    std::fs::write(
        case.path("far.obj"),
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1 2 99\n",
    )
    .unwrap();
    let msg = case.fails(&[]);
    assert!(
        msg.contains("far.obj, line 5") && msg.contains("out of bounds"),
        "{msg}"
    );
}

#[test]
fn an_mtl_naming_a_missing_texture_is_named() {
    let case = Case::new(&mesh_scene("m.obj"));
    std::fs::write(
        case.path("m.mtl"),
        "newmtl skin\nKd 1 1 1\nmap_Kd missing.png\n",
    )
    .unwrap();
    std::fs::write(
        case.path("m.obj"),
        "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl skin\nf 1 2 3\n",
    )
    .unwrap();
    let msg = case.fails(&[]);
    assert!(
        msg.contains("m.mtl, line 3") && msg.contains("missing.png"),
        "{msg}"
    );
}

#[test]
fn a_gltf_with_a_broken_buffer_is_an_error() {
    let case = Case::new(&mesh_scene("box.gltf"));
    let models = repo().join("assets/models/BoxTextured");
    std::fs::copy(models.join("BoxTextured.gltf"), case.path("box.gltf")).unwrap();
    std::fs::copy(
        models.join("CesiumLogoFlat.png"),
        case.path("CesiumLogoFlat.png"),
    )
    .unwrap();
    let bin = std::fs::read(models.join("BoxTextured0.bin")).unwrap();
    std::fs::write(case.path("BoxTextured0.bin"), &bin[..100]).unwrap();
    let msg = case.fails(&[]);
    assert!(
        msg.contains("box.gltf, buffers[0]") && msg.contains("100 bytes"),
        "{msg}"
    );
    // Broken JSON.
    std::fs::write(case.path("box.gltf"), "{ \"asset\": ").unwrap();
    let msg = case.fails(&[]);
    assert!(
        msg.contains("box.gltf") && msg.contains("not valid glTF"),
        "{msg}"
    );
}

#[test]
fn a_profile_of_one_point_is_an_error() {
    let text = "[[objects]]\nrevolution = { profile = [[1.0, 0.0]] }\n";
    let msg = Case::new(text).fails(&[]);
    assert!(msg.contains("line 2, key `objects[0].revolution`"), "{msg}");
    assert!(msg.contains("at least 2 points"), "{msg}");
}

#[test]
fn a_missing_mesh_file_is_named() {
    let msg = Case::new(&mesh_scene("nowhere.obj")).fails(&[]);
    assert!(
        msg.contains("key `objects[0].mesh`") && msg.contains("no such file"),
        "{msg}"
    );
}

/// A scene whose cube map is `cube`, with face images written by `faces`.
fn cube_case(cube: &str, faces: &[(&str, u32, u32)]) -> Case {
    let text = format!(
        "[textures.sky]\ncube = {cube}\n\n[skybox]\ntexture = \"sky\"\n\n[[objects]]\ncube = {{}}\n"
    );
    let case = Case::new(&text);
    for (name, w, h) in faces {
        image::RgbImage::new(*w, *h).save(case.path(name)).unwrap();
    }
    case
}

const SIX: &str = r#"{ posx = "px.png", negx = "nx.png", posy = "py.png", negy = "ny.png", posz = "pz.png", negz = "nz.png" }"#;

#[test]
fn cube_faces_of_different_sizes_are_an_error() {
    let mut faces = vec![
        ("px.png", 8, 8),
        ("nx.png", 8, 8),
        ("py.png", 8, 8),
        ("ny.png", 4, 4),
    ];
    faces.extend([("pz.png", 8, 8), ("nz.png", 8, 8)]);
    let msg = cube_case(SIX, &faces).fails(&[]);
    assert!(
        msg.contains("textures.sky.cube") && msg.contains("one size"),
        "{msg}"
    );
}

#[test]
fn a_non_square_cube_face_is_an_error() {
    let mut faces = vec![
        ("px.png", 8, 4),
        ("nx.png", 8, 8),
        ("py.png", 8, 8),
        ("ny.png", 8, 8),
    ];
    faces.extend([("pz.png", 8, 8), ("nz.png", 8, 8)]);
    let msg = cube_case(SIX, &faces).fails(&[]);
    assert!(msg.contains("posx") && msg.contains("square"), "{msg}");
}

#[test]
fn a_cross_that_is_not_4_by_3_is_an_error() {
    let msg = cube_case(r#"{ cross = "cross.png" }"#, &[("cross.png", 50, 30)]).fails(&[]);
    assert!(
        msg.contains("textures.sky.cube.cross") && msg.contains("4:3"),
        "{msg}"
    );
    let msg = cube_case(r#"{ cross = "cross.png" }"#, &[("cross.png", 30, 50)]).fails(&[]);
    assert!(msg.contains("3:4"), "{msg}");
}

#[test]
fn cubemap_writes_six_faces() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("faces");
    let o = baft(&[
        "cubemap",
        "examples/textbook-cube.toml",
        "--at",
        "0,0,-4",
        "--size",
        "32",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for face in ["posx", "negx", "posy", "negy", "posz", "negz"] {
        let img = image::open(out.join(format!("{face}.png")))
            .unwrap()
            .to_rgb8();
        assert_eq!(img.dimensions(), (32, 32));
    }
    let o = baft(&[
        "cubemap",
        "examples/textbook-cube.toml",
        "--at",
        "0,0",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a point"));
}

#[test]
fn the_shadow_map_view_writes_the_lights_depth_buffer() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("depth.png");
    let o = baft(&[
        "render",
        "examples/reference/shadow_map.toml",
        "--view",
        "shadow-map=0",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = image::open(&out).unwrap().to_luma8();
    assert_eq!(img.dimensions(), (512, 512), "the buffer's own size");
    let distinct: std::collections::BTreeSet<u8> = img.pixels().map(|p| p.0[0]).collect();
    assert!(distinct.len() > 50, "a depth picture, not a flat one");
    let case = Case::new(&good_quad());
    let msg = case.fails(&["--view", "shadow-map=3"]);
    assert!(msg.contains("no shadow map 3"), "{msg}");
    let msg = case.fails(&["--view", "wireframes"]);
    assert!(
        msg.contains("unknown view `wireframes`")
            && [
                "uv", "mip", "affine", "overdraw", "normals", "tiles", "depth"
            ]
            .iter()
            .all(|v| msg.contains(v))
            && msg.contains("shadow-map"),
        "{msg}"
    );
    let msg = case.fails(&["--view", "uv=2"]);
    assert!(msg.contains("takes no argument"), "{msg}");
}

#[test]
fn the_fragment_views_write_pictures_of_the_scenes_size() {
    let dir = tempfile::tempdir().unwrap();
    // Each view with the fewest colours a picture of it has: the floor is
    // one quad, so its overdraw is 1 fragment or none.
    for (view, colours) in [
        ("uv", 20),
        ("mip", 20),
        ("affine", 20),
        ("overdraw", 2),
        ("depth", 20),
        ("wireframe", 20),
    ] {
        let out = dir.path().join(format!("{view}.png"));
        let o = baft(&[
            "render",
            "examples/reference/floor_mandrill_mipmap.toml",
            "--view",
            view,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let img = image::open(&out).unwrap().to_rgb8();
        let normal = dir.path().join("picture.png");
        let o = baft(&[
            "render",
            "examples/reference/floor_mandrill_mipmap.toml",
            "-o",
            normal.to_str().unwrap(),
        ]);
        assert!(o.status.success());
        let picture = image::open(&normal).unwrap().to_rgb8();
        assert_eq!(img.dimensions(), picture.dimensions(), "{view}");
        assert_ne!(
            img.as_raw(),
            picture.as_raw(),
            "the {view} view is not the picture"
        );
        let distinct: std::collections::BTreeSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
        assert!(
            distinct.len() >= colours,
            "{view}: {} colours",
            distinct.len()
        );
    }
}

#[test]
fn explain_draws_the_perspective_figure_and_names_the_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("perspective.png");
    let o = baft(&["explain", "perspective", "-o", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!(img.height(), 320);
    assert!(img.width() > 3 * 320, "three panels");
    let o = baft(&["explain", "g-of-x", "-o", out.to_str().unwrap()]);
    assert!(!o.status.success());
    let msg = String::from_utf8_lossy(&o.stderr);
    let names = [
        "perspective",
        "g-of-f",
        "pipeline",
        "subrect",
        "cube-layout",
        "filtering",
        "shadow-buffer",
    ];
    assert!(msg.contains("unknown figure `g-of-x`"), "{msg}");
    for name in names {
        assert!(msg.contains(name), "{name} is not listed: {msg}");
    }
    // Every figure writes a picture (what each shows is tested in the
    // library).
    for name in &names[1..] {
        let out = dir.path().join(format!("{name}.png"));
        let o = baft(&["explain", name, "-o", out.to_str().unwrap()]);
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let img = image::open(&out).unwrap().to_rgb8();
        assert!(img.width() >= 300 && img.height() >= 300, "{name}");
    }
}
