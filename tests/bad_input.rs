//! Bad and extreme input through the C ABI: `tests/c/bad_input.c`, one case
//! a run, linked against gerel and against Mesa's `libOSMesa.so.8`. Each
//! case must end by itself within a time limit, without a signal or a
//! panic message, and print what Mesa prints (the GL error after each
//! call); where Mesa crashes, what the specification names.

mod common;

use common::{cargo_build, root, run};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Each case, and what it must print where Mesa cannot be asked (it
/// crashes on them): `None` to compare with Mesa.
const CASES: [(&str, Option<&str>); 24] = [
    // glPixelMapusv/uiv of size 1000 over a 16-value array: read past it.
    ("pixelmap_usv", None),
    // A 20000² glCopyPixels: 7.8 GB allocated and 11 s before clipping.
    ("copy_huge", None),
    // A 20000² glDrawPixels mostly off the window: unpacked whole.
    ("draw_huge", None),
    // glPixelZoom(1e9, 1e9) and (NaN, NaN): loops over 2·10⁹ pixels.
    ("zoom_huge", None),
    // glWindowPos2f(NaN, NaN) then a 100×100 glDrawPixels: 4 s.
    ("windowpos_nan", None),
    // glReadPixels(20, 0, 1, INT_MAX): every row visited, 5 s.
    ("read_tall", None),
    // A list that begins a primitive and calls itself: nesting ends at 64,
    // each nested glBegin and the surplus glEnds GL_INVALID_OPERATION.
    ("list_self", Some("list self: 0x502\nread after: 0x0\n")),
    ("list_self2", None),
    ("list_self3", Some("list self 3: 0x502\nread after: 0x0\n")),
    ("list_self4", None),
    // A stencil renderbuffer as the depth attachment: had panicked.
    ("fbo_stencil_on_depth", None),
    // GL_AUTO_NORMAL over a map of order 1 in u: had panicked.
    ("auto_normal", None),
    // glPixelMapfv of size 2³⁰ compiled into a list: copied before the
    // size was checked (the error is raised when the list runs).
    ("pixelmap_list", None),
    // Each mode with 100,003 vertices between glBegin and glEnd: drawn in
    // pieces (5·10⁷ points had taken 11 GB); the pixels as Mesa's.
    ("long_primitives", None),
    // glGenLists(10⁸): a run of names, not an entry each (53 s and 7.6 GB;
    // Mesa takes 54 s and 9.7 GB, too long to ask: the spec's answers).
    (
        "gen_lists_huge",
        Some(concat!(
            "gen lists 10^8: 0x0\nfirst 1\nis list: 1 1 0\nlist in the block: 0x0\nafter delete: 0 1\n",
            "next: 100000001\ndelete: 0x0\nis list: 0 0\nread after: 0x0\n"
        )),
    ),
    // 2²² texture and buffer names: nothing kept per name until bound
    // (3.4 s and 280 MB for the textures had gone to a set of the names
    // generated; Mesa prints the same but takes 8 s and 5 GB: not asked).
    (
        "gen_names_huge",
        Some(concat!(
            "gen textures: 0x0\nlast 4194304\nis texture: 1 0\ndelete textures: 0x0\n",
            "gen buffers: 0x0\nlast 4194304\ndelete buffers: 0x0\nread after: 0x0\n"
        )),
    ),
    // 4096² images under a 1 GiB address-space limit: GL_OUT_OF_MEMORY (it
    // had been an abort), then the context draws on.
    ("teximage_oom", None),
    // Vertex array strides above GL_MAX_VERTEX_ATTRIB_STRIDE (2048).
    ("stride_max", None),
    // A 2 GiB glBufferData under a 1 GiB address-space limit:
    // GL_OUT_OF_MEMORY, then a small store is drawn from.
    ("buffer_oom", None),
    // glMapBuffer of an empty store: GL_INVALID_OPERATION, null.
    ("map_empty_buffer", None),
    // glGenLists after a list named 0xFFFFFFFF: had given that name again.
    ("lists_after_max", None),
    // GL_MAX_CLIENT_ATTRIB_STACK_DEPTH and GL_ALIASED_*_RANGE: had been refused.
    ("limits", None),
    // The viewport's origin, clear colour, depth range and border colour as
    // Mesa clamps them.
    ("clamps", None),
    // OSMesaCreateContextExt with negative sizes: no context.
    ("osmesa_bits", None),
];

/// Each case's limit: all of them take milliseconds now; Mesa's slowest
/// (the copy) about 1.3 s on the CI machine.
const LIMIT: Duration = Duration::from_secs(20);

/// `program case` under the time limit: its standard output and error,
/// or a failure naming what went wrong.
fn run_case(program: &Path, case: &str) -> (String, String) {
    let mut child =
        Command::new(program).arg(case).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("the case starts");
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            let out = child.wait_with_output().expect("output");
            let (stdout, stderr) =
                (String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned());
            assert!(status.success(), "{case} under {}: {status}\n{stdout}{stderr}", program.display());
            return (stdout, stderr);
        }
        if start.elapsed() > LIMIT {
            let _ = child.kill();
            panic!("{case} under {}: no end within {LIMIT:?}", program.display());
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

fn link(object: &Path, out: PathBuf, libs: &[String]) -> PathBuf {
    run(Command::new("cc").arg(object).arg("-o").arg(&out).args(libs).arg("-lm"));
    out
}

#[test]
fn bad_input_ends_as_mesa_ends_it_without_a_crash_or_a_hang() {
    let lib_dir = cargo_build(&["--lib"]);
    let out = root().join("target").join("bad_input");
    std::fs::create_dir_all(&out).unwrap();
    let object = out.join("bad_input.o");
    let include = format!("-I{}", root().join("include").display());
    run(Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror", &include, "-c"])
        .arg(root().join("tests/c/bad_input.c"))
        .arg("-o")
        .arg(&object));
    let gerel = link(
        &object,
        out.join("bad_input_gerel"),
        &[format!("-L{}", lib_dir.display()), "-lgerel".into(), format!("-Wl,-rpath,{}", lib_dir.display())],
    );
    let mesa = link(&object, out.join("bad_input_mesa"), &["-l:libOSMesa.so.8".into()]);
    for (case, expected) in CASES {
        let (ours, stderr) = run_case(&gerel, case);
        assert!(
            !stderr.contains("panicked") && !stderr.contains("internal error"),
            "{case}: gerel panicked:\n{stderr}"
        );
        let theirs = match expected {
            Some(e) => e.to_string(),
            None => run_case(&mesa, case).0,
        };
        assert_eq!(ours, theirs, "{case}: gerel's errors, then Mesa's (or the spec's)");
        println!("{case}: {}", ours.replace('\n', "; "));
    }
}
