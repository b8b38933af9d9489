//! piglit (Debian's `piglit` package), the peer test suite, on gerel through
//! GLX and the drop-in directory: ~70 key tests of lighting, clipping, texturing,
//! rasterization rules, readback, errors, display lists, multisampling,
//! framebuffer objects and the accumulation buffer must pass, and the
//! whole GL 1.x subset must give what `docs/piglit.md` records for gerel (a
//! change either way must be recorded with `gerel piglit --reference --out
//! docs/piglit.md`).

mod common;

use common::{cargo_build_release, root, run as check};
use std::collections::BTreeMap;
use std::process::Command;

const KEY_TESTS: &[&str] = &[
    // lighting
    "spec@!opengl 1.0@gl-1.0-spot-light",
    "spec@!opengl 1.1@infinite-spot-light",
    "spec@!opengl 1.1@two-sided-lighting",
    "spec@!opengl 1.2@gl-1.2-rescale-normal",
    "spec@!opengl 1.1@dlist-color-material",
    "spec@!opengl 1.1@draw-arrays-colormaterial",
    "spec@!opengl 1.1@gl-1.1-color-material-array",
    "spec@!opengl 1.0@gl-1.0-dlist-materials",
    // clipping
    "spec@!opengl 1.1@clipflat",
    "spec@!opengl 1.1@line-flat-clip-color",
    "spec@!opengl 1.1@triangle-guardband-viewport",
    "spec@!opengl 1.1@degenerate-prims",
    // rasterization rules
    "spec@!opengl 1.1@fragment-center",
    "spec@!opengl 1.0@gl-1.0-edgeflag",
    "spec@!opengl 1.0@gl-1.0-edgeflag-quads",
    "spec@!opengl 1.1@polygon-mode",
    "spec@!opengl 1.1@lineloop",
    "spec@!opengl 1.1@longprim",
    "spec@!opengl 1.1@depthfunc",
    "spec@!opengl 1.1@hiz",
    "spec@!opengl 1.0@gl-1.0-scissor-polygon",
    "spec@!opengl 1.0@gl-1.0-scissor-many",
    // readback and buffers
    "spec@!opengl 1.0@gl-1.0-readpixels-oob",
    "spec@!opengl 1.1@readpix-z",
    "spec@!opengl 1.0@gl-1.0-simple-readbuffer",
    "spec@!opengl 1.1@read-front",
    "spec@!opengl 1.0@gl-1.0-front-invalidate-back",
    "spec@!opengl 1.0@gl-1.0-swapbuffers-behavior",
    "spec@!opengl 1.0@gl-1.0-drawbuffer-modes",
    // errors and display lists
    "spec@!opengl 1.1@geterror-inside-begin",
    "spec@!opengl 1.1@geterror-invalid-enum",
    "spec@!opengl 1.0@gl-1.0-dlist-beginend",
    "spec@!opengl 1.1@dlist-fdo3129-01",
    "spec@!opengl 1.1@gl-1.1-drawarrays-vertex-count 100000 varray gl_quads",
    // texturing
    "spec@!opengl 1.0@gl-1.0-textured-triangle",
    "spec@!opengl 1.1@texgen",
    "spec@!opengl 1.1@texwrap 2d bordercolor",
    "spec@!opengl 1.1@copytexsubimage",
    "spec@!opengl 1.1@proxy-texture",
    "spec@!opengl 1.1@push-pop-texture-state",
    "spec@!opengl 1.3@texunits",
    "spec@!opengl 1.3@gl-1.3-texture-env",
    "spec@ext_texture_env_combine@texture-env-combine",
    "spec@arb_texture_env_crossbar@crossbar",
    "spec@!opengl 1.5@depth-tex-compare",
    "spec@arb_depth_texture@texdepth",
    // the raster position, pixel rectangles, fog, buffer objects
    "spec@!opengl 1.0@gl-1.0-rastercolor",
    "spec@!opengl 1.0@gl-1.0-dlist-bitmap",
    "spec@!opengl 1.0@gl-1.0-drawpixels-depth-test",
    "spec@!opengl 1.0@gl-1.0-scissor-copypixels",
    "spec@!opengl 1.1@draw-pixel-with-texture",
    "spec@!opengl 1.1@fog-modes",
    // a visual without alpha bits
    "spec@!opengl 1.4@gl-1.4-rgba-mipmap-texture-with-rgb-visual",
    "spec@!opengl 1.1@gl-1.1-drawarrays-vertex-count 100000 vbo gl_quads",
    // blending, stippling, 3D and cube textures, selection and feedback, evaluators
    "spec@!opengl 1.4@blendsquare",
    "spec@!opengl 1.0@gl-1.0-rendermode-feedback",
    "spec@!opengl 1.1@linestipple",
    "spec@!opengl 1.2@tex3d",
    "spec@arb_texture_cube_map@cubemap",
    "spec@!opengl 1.1@dlist-fdo31590",
    // multisampling, framebuffer objects, packed and float depth-stencil, accumulation
    "spec@!opengl 1.1@depthstencil-default_fb-blit samples=4",
    "spec@!opengl 1.1@draw-pixels samples=4",
    "spec@!opengl 1.4@copy-pixels samples=2",
    "spec@arb_depth_texture@depthstencil-render-miplevels 585 d=z24",
    "spec@arb_depth_texture@get-renderbuffer-internalformat",
    "spec@!opengl 1.1@depthstencil-default_fb-readpixels-32f_24_8_rev",
    "spec@!opengl 1.1@getteximage-depth",
    "spec@!opengl 1.1@clear-accum",
    "spec@!opengl 1.1@max-texture-size",
];

/// The release build: the record (docs/piglit.md) is made with it, and some
/// tests stream enough texture data that a debug build meets their timeout.
fn gerel() -> std::path::PathBuf {
    cargo_build_release(&["--bin", "gerel", "--lib"]).join("gerel")
}

/// Test name → gerel's result, from a report's table.
fn gerel_column(report: &str) -> BTreeMap<String, String> {
    report
        .lines()
        .filter_map(|l| {
            let cells: Vec<&str> = l.split(" | ").collect();
            let name = cells.first()?.strip_prefix("| `")?.strip_suffix('`')?;
            Some((name.to_string(), cells.get(1)?.trim().to_string()))
        })
        .collect()
}

#[test]
fn key_piglit_tests_pass_on_gerel() {
    let out = check(Command::new(gerel()).arg("piglit").arg("--only").args(KEY_TESTS));
    let report = String::from_utf8_lossy(&out.stdout);
    let results = gerel_column(&report);
    assert_eq!(results.len(), KEY_TESTS.len());
    assert!(results.values().all(|r| r == "pass"), "{report}");
    println!("{} key piglit tests pass on gerel", results.len());
}

#[test]
fn the_gl1x_subset_gives_what_docs_piglit_md_records() {
    let fresh = root().join("target/piglit-gerel.md");
    check(Command::new(gerel()).arg("piglit").arg("--out").arg(&fresh));
    let fresh_report = std::fs::read_to_string(&fresh).unwrap();
    let now = gerel_column(&fresh_report);
    // A changed result's whole line (with the runner's reason: the signal of a crash).
    let line_of =
        |name: &str| fresh_report.lines().find(|l| l.contains(&format!("`{name}`"))).unwrap_or("").to_string();
    let recorded = gerel_column(&std::fs::read_to_string(root().join("docs/piglit.md")).expect("docs/piglit.md"));
    assert_eq!(now.len(), 448, "the subset is piglit's 448 GL 1.x and point-sprite tests");
    let changed: Vec<String> = now
        .iter()
        .filter(|(name, r)| recorded.get(*name) != Some(r))
        .map(|(name, r)| format!("{name}: now {r}, recorded {:?} ({})", recorded.get(name), line_of(name)))
        .collect();
    assert!(
        changed.is_empty(),
        "gerel's piglit results changed; record them with `cargo run --release -- piglit --reference --out \
         docs/piglit.md`:\n{}",
        changed.join("\n")
    );
    let passes = now.values().filter(|r| *r == "pass").count();
    println!("piglit GL 1.x subset on gerel: {passes} of {} pass, as recorded", now.len());
}
