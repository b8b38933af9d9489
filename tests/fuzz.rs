//! A seeded random-call fuzzer over gerel's GL entry points (issue 16).
//!
//! Every function `include/GL/gl.h` declares is called with random
//! arguments drawn by type: valid enumerants (every `GL_*` constant of the
//! header) and junk ones, boundary integers, NaN, infinities, denormals and
//! huge floats, and pointers into large buffers (constant data for `const`
//! pointers, a separate buffer for results). The generated C program
//! (`target/<profile>/fuzz/calls.c`) runs on a 64×64 OSMesa context of
//! gerel's, in child processes, one per seed, each with a time limit; each
//! run must end normally (no signal), print no internal-error message (a
//! caught panic), finish in time, get a GL error code from every
//! `glGetError`, and read the framebuffer back at the end.
//!
//! The arguments stay within what a correct program may pass: sizes and
//! counts of calls that take pointers (and of the pixel-store, array-drawing
//! and evaluator-mesh calls, whose values size what is read or done) are
//! small, so no call can ask legitimately for more memory or work than the
//! buffers hold; every other integer may be a boundary value (`INT_MAX`,
//! `INT_MIN`, −1, 2¹⁶, 2²⁰).
//!
//! `cargo test` runs 10 seeds of 30,000 calls; `GEREL_FUZZ_SEEDS=N` and
//! `GEREL_FUZZ_CALLS=M` run more (`GEREL_FUZZ_SEEDS=200 cargo test --release
//! --test fuzz`).

mod common;

use common::{cargo_build, root};
use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// One declared function: name, return type, parameter types.
struct Prototype {
    name: String,
    params: Vec<String>,
}

/// The prototypes and `GL_*` constants of a cbindgen header.
fn parse_header(text: &str) -> (Vec<Prototype>, Vec<u64>) {
    let mut enums: BTreeMap<u64, ()> = BTreeMap::new();
    for line in text.lines() {
        let mut words = line.split_whitespace();
        if let (Some("#define"), Some(name), Some(value)) = (words.next(), words.next(), words.next())
            && name.starts_with("GL_")
        {
            let v = value.trim_start_matches('(').trim_end_matches(')');
            let parsed = match v.strip_prefix("0x") {
                Some(h) => u64::from_str_radix(h.trim_end_matches(['u', 'U', 'l', 'L']), 16).ok(),
                None => v.trim_end_matches(['u', 'U', 'l', 'L']).parse().ok(),
            };
            if let Some(v) = parsed.filter(|&v| v <= u32::MAX as u64) {
                enums.insert(v, ());
            }
        }
    }
    // Declarations end with ';' and may span lines.
    let mut protos = Vec::new();
    let mut pending = String::new();
    for line in text.lines() {
        let t = line.trim();
        if pending.is_empty() && !(t.contains(" gl") && t.contains('(')) {
            continue;
        }
        if t.starts_with('#') || t.starts_with("//") {
            continue;
        }
        pending.push(' ');
        pending.push_str(t);
        if !t.ends_with(';') {
            continue;
        }
        let decl = std::mem::take(&mut pending);
        let (Some(open), Some(close)) = (decl.find('('), decl.rfind(')')) else { continue };
        if decl.contains("(*") {
            continue; // takes a function pointer
        }
        let Some(name) = decl[..open].split_whitespace().last().map(|n| n.trim_start_matches('*').to_string()) else {
            continue;
        };
        if !name.starts_with("gl") {
            continue;
        }
        let inner = decl[open + 1..close].trim();
        let params = if inner == "void" || inner.is_empty() {
            Vec::new()
        } else {
            inner
                .split(',')
                .map(|p| {
                    // Drop the parameter's name: the last word unless the type ends in '*'.
                    let p = p.trim();
                    match p.rfind(['*', ' ']) {
                        Some(i) if p.as_bytes()[i] == b'*' => p[..=i].to_string(),
                        Some(i) => p[..i].trim().to_string(),
                        None => p.to_string(),
                    }
                })
                .collect()
        };
        protos.push(Prototype { name, params });
    }
    (protos, enums.into_keys().collect())
}

/// Calls whose integers size what is read from client memory or the work
/// done, though they take no pointer: their integers stay small.
fn sizes_work(name: &str) -> bool {
    name.starts_with("glPixelStore")
        || name.starts_with("glDrawArrays")
        || name.starts_with("glArrayElement")
        || name.starts_with("glEvalMesh")
        || name.starts_with("glEvalPoint")
        || name.starts_with("glMapGrid")
        || name.starts_with("glDrawRangeElements")
}

/// The C expression of a random argument of type `ty` for `name`.
fn argument(ty: &str, big: bool) -> String {
    let compact: String = ty.split_whitespace().collect();
    if compact.ends_with("*const*") {
        // An array of pointers to read (glMultiDrawElements' indices): valid pointers.
        return format!("({ty}) pointer_array()");
    }
    if ty.contains('*') {
        let out = !ty.trim_start().starts_with("const");
        return format!("({ty}) {}", if out { "out_ptr()" } else { "in_ptr()" });
    }
    let base = ty.trim_start_matches("const ").trim();
    match base {
        "GLenum" => "pick_enum()".into(),
        "GLbitfield" => "(GLbitfield) pick_bits()".into(),
        "GLboolean" => "(GLboolean) (next() % 3)".into(),
        // A size-giving call's floats are sizes too (glPixelStoref's row length).
        "GLfloat" | "GLclampf" | "float" if !big => "(GLfloat) pick_int(0)".into(),
        "GLdouble" | "GLclampd" | "double" if !big => "(GLdouble) pick_int(0)".into(),
        "GLfloat" | "GLclampf" | "float" => "(GLfloat) pick_double()".into(),
        "GLdouble" | "GLclampd" | "double" => "pick_double()".into(),
        _ => format!("({base}) {}", if big { "pick_int(1)" } else { "pick_int(0)" }),
    }
}

/// The generated driver: `calls SEED N`.
fn driver(protos: &[Prototype], enums: &[u64]) -> String {
    let mut c = String::from(
        "/* Generated by tests/fuzz.rs: random calls of every GL function. */\n\
         #include <GL/gl.h>\n#include <GL/osmesa.h>\n#include <math.h>\n#include <float.h>\n\
         #include <stdio.h>\n#include <stdlib.h>\n#include <stdint.h>\n#include <string.h>\n\n\
         static uint64_t state;\n\
         static uint32_t next(void) { state ^= state << 13; state ^= state >> 7; state ^= state << 17; return (uint32_t) (state >> 16); }\n\
         /* 64 MB of constant input (each word a small number: in range as an index, a denormal as a float) and 64 MB for results. */\n\
         #define BUFFER (64u << 20)\n\
         static unsigned char *input, *output;\n\
         static void *in_ptr(void) { return input + (next() % 256) * 16; }\n\
         static void *out_ptr(void) { return output + (next() % 256) * 16; }\n\
         static const void *pointers[64];\n\
         static const void *const *pointer_array(void) { int k; for (k = 0; k < 64; k++) pointers[k] = in_ptr(); return pointers; }\n",
    );
    c.push_str("static const GLenum enums[] = {");
    for (k, e) in enums.iter().enumerate() {
        if k % 12 == 0 {
            c.push_str("\n   ");
        }
        c.push_str(&format!("0x{e:x}u, "));
    }
    c.push_str(
        "\n};\n\
         /* The enumerants fixed-function programs pass most: a valid one is likely enough that calls get past their checks. */\n\
         static const GLenum common_enums[] = { COMMON_ENUMS };\n\
         static GLenum pick_enum(void) {\n\
            switch (next() % 8) {\n\
            case 0: return next();\n\
            case 1: return next() % 16;\n\
            case 2: case 3: return enums[next() % (sizeof enums / sizeof enums[0])];\n\
            default: return common_enums[next() % (sizeof common_enums / sizeof common_enums[0])];\n\
            }\n\
         }\n\
         static unsigned pick_bits(void) { return next() % 4 ? (1u << (next() % 32)) | (next() % 4 ? 0 : next()) : next(); }\n\
         static long pick_int(int big) {\n\
            static const long small[] = { 0, 1, 2, 3, 4, 7, 8, 16, 33, 64, -1 };\n\
            static const long huge[] = { 2147483647L, -2147483647L - 1, -1, 65536, 1 << 20, 255, 256, 4095 };\n\
            if (big && next() % 4 == 0) return huge[next() % 8];\n\
            return small[next() % 11];\n\
         }\n\
         static double pick_double(void) {\n\
            static const double v[] = { 0, 1, -1, 0.5, 2, 10, -3.5, 1e-40, 1e30, -1e30, FLT_MAX, 1e300, 0.0 / 0.0, 1.0 / 0.0, -1.0 / 0.0, -0.0 };\n\
            return next() % 3 ? v[next() % 16] : (double) (int32_t) next() / 65536.0;\n\
         }\n\
         static const char *call(unsigned k) {\n   switch (k) {\n",
    );
    for (k, p) in protos.iter().enumerate() {
        let pointers = p.params.iter().any(|t| t.contains('*'));
        let args: Vec<String> = p
            .params
            .iter()
            .map(|t| {
                let is_float = ["GLfloat", "GLclampf", "GLdouble", "GLclampd"].iter().any(|f| t.trim() == *f);
                // Floats stay wild but in the size-giving calls; integers stay
                // small in any call that reads or writes client memory.
                argument(t, if is_float { !sizes_work(&p.name) } else { !pointers && !sizes_work(&p.name) })
            })
            .collect();
        c.push_str(&format!("   case {k}: {}({}); return \"{}\";\n", p.name, args.join(", "), p.name));
    }
    let c = c.replace("COMMON_ENUMS", &COMMON_ENUMS.split_whitespace().collect::<Vec<_>>().join(" "));
    let mut c = c;
    c.push_str(&format!(
        "   }}\n   return \"\";\n}}\n\
         int main(int argc, char **argv)\n{{\n\
            static GLubyte pixels[64 * 64 * 4];\n\
            unsigned long i, calls = argc > 2 ? strtoul(argv[2], 0, 10) : 1000, clean = 0;\n\
            /* FUZZ_TRACE=1: each call's name and error on stderr, after any message of its own. */\n\
            int trace = getenv(\"FUZZ_TRACE\") != NULL;\n\
            OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);\n\
            state = 0x9E3779B97F4A7C15ull ^ (argc > 1 ? strtoull(argv[1], 0, 10) : 1);\n\
            input = calloc(BUFFER, 1); output = calloc(BUFFER, 1);\n\
            if (!ctx || !input || !output || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 64, 64)) return 2;\n\
            for (i = 0; i < BUFFER / 4; i++) ((uint32_t *) input)[i] = (uint32_t) (i * 2654435761u >> 26);\n\
            for (i = 0; i < calls; i++) {{\n\
               const char *name = call(next() % {n});\n\
               GLenum e = glGetError();\n\
               clean += e == GL_NO_ERROR;\n\
               if (trace) fprintf(stderr, \"call %lu: %s -> 0x%x\\n\", i, name, e);\n\
               switch (e) {{ case GL_NO_ERROR: case GL_INVALID_ENUM: case GL_INVALID_VALUE: case GL_INVALID_OPERATION:\n\
                  case GL_STACK_OVERFLOW: case GL_STACK_UNDERFLOW: case GL_OUT_OF_MEMORY: case 0x0506: case 0x8031: break;\n\
                  default: printf(\"call %lu, %s: glGetError gave 0x%x\\n\", i, name, e); return 3; }}\n\
            }}\n\
            /* Out of any glBegin and list, then the framebuffer read back. */\n\
            glEnd(); glEndList(); glGetError();\n\
            glRenderMode(GL_RENDER); glBindFramebuffer(GL_FRAMEBUFFER, 0); glGetError();\n\
            memset(output, 0xAB, 64 * 64 * 4);\n\
            glPixelStorei(GL_PACK_ALIGNMENT, 4); glPixelStorei(GL_PACK_ROW_LENGTH, 0); glPixelStorei(GL_PACK_SKIP_ROWS, 0);\n\
            glPixelStorei(GL_PACK_SKIP_PIXELS, 0); glPixelStorei(GL_PACK_SWAP_BYTES, 0); glPixelStorei(GL_PACK_LSB_FIRST, 0);\n\
            glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);\n\
            glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, output);\n\
            if (glGetError() != GL_NO_ERROR) {{ printf(\"the framebuffer cannot be read back\\n\"); return 4; }}\n\
            printf(\"ok %lu calls, %lu without error\\n\", calls, clean);\n\
            OSMesaDestroyContext(ctx);\n\
            return 0;\n}}\n",
        n = protos.len()
    ));
    c
}

/// The enumerants most calls of fixed-function programs take (a C list).
const COMMON_ENUMS: &str =
    "GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_PROXY_TEXTURE_2D, GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_LUMINANCE_ALPHA,
GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX, GL_BITMAP, GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT,
GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_DOUBLE, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT_8_8_8_8_REV,
GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LIGHT0, GL_LIGHT1, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION,
GL_SPOT_DIRECTION, GL_SPOT_CUTOFF, GL_SPOT_EXPONENT, GL_CONSTANT_ATTENUATION, GL_EMISSION, GL_SHININESS,
GL_AMBIENT_AND_DIFFUSE, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_AMBIENT,
GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_POINT, GL_LINE, GL_FILL, GL_FLAT, GL_SMOOTH, GL_CW, GL_CCW,
GL_DEPTH_TEST, GL_LIGHTING, GL_BLEND, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_FOG, GL_CULL_FACE,
GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL, GL_LINE_STIPPLE, GL_POLYGON_STIPPLE, GL_LINE_SMOOTH,
GL_POINT_SMOOTH, GL_POLYGON_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_CLIP_PLANE0,
GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_AUTO_NORMAL, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_VERTEX_3,
GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_2, GL_MAP1_COLOR_4, GL_COLOR_LOGIC_OP, GL_MULTISAMPLE, GL_DITHER,
GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO, GL_DST_COLOR, GL_FUNC_ADD, GL_MIN, GL_LESS, GL_LEQUAL,
GL_EQUAL, GL_GREATER, GL_ALWAYS, GL_NEVER, GL_KEEP, GL_REPLACE, GL_INCR, GL_DECR_WRAP, GL_INVERT, GL_XOR,
GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_S, GL_T, GL_R, GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR,
GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_OBJECT_PLANE, GL_EYE_PLANE, GL_TEXTURE_ENV,
GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR, GL_MODULATE, GL_DECAL, GL_ADD, GL_COMBINE, GL_COMBINE_RGB,
GL_SOURCE0_RGB, GL_OPERAND0_RGB, GL_PREVIOUS, GL_CONSTANT, GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER,
GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_TEXTURE_BORDER_COLOR,
GL_GENERATE_MIPMAP, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE, GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_MAX_LEVEL,
GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_LOD_BIAS, GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_COLOR,
GL_EXP, GL_EXP2, GL_FOG_COORD_SRC, GL_FOG_COORD, GL_FRAGMENT_DEPTH, GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH,
GL_UNPACK_SKIP_ROWS, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
GL_MAP_COLOR, GL_INDEX_SHIFT, GL_RED_SCALE, GL_DEPTH_BIAS, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_R_TO_R,
GL_PIXEL_MAP_S_TO_S, GL_COLOR, GL_DEPTH, GL_STENCIL, GL_RENDER, GL_SELECT, GL_FEEDBACK, GL_2D, GL_3D_COLOR,
GL_4D_COLOR_TEXTURE, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_INDEX_ARRAY,
GL_EDGE_FLAG_ARRAY, GL_FOG_COORD_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_V3F, GL_C4UB_V3F, GL_T2F_C4F_N3F_V3F,
GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_PIXEL_PACK_BUFFER, GL_PIXEL_UNPACK_BUFFER, GL_STATIC_DRAW,
GL_STREAM_DRAW, GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE, GL_BUFFER_SIZE, GL_SAMPLES_PASSED, GL_QUERY_RESULT,
GL_QUERY_RESULT_AVAILABLE, GL_FRAMEBUFFER, GL_RENDERBUFFER, GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT,
GL_STENCIL_ATTACHMENT, GL_DEPTH_COMPONENT24, GL_STENCIL_INDEX8, GL_RGBA8, GL_TEXTURE0, GL_TEXTURE1,
GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD, GL_FASTEST, GL_NICEST, GL_PERSPECTIVE_CORRECTION_HINT,
GL_POINT_SIZE_MIN, GL_POINT_DISTANCE_ATTENUATION, GL_POINT_FADE_THRESHOLD_SIZE, GL_CURRENT_COLOR,
GL_MODELVIEW_MATRIX, GL_VIEWPORT, GL_MAX_TEXTURE_SIZE, GL_EXTENSIONS, GL_VERSION, GL_COEFF, GL_ORDER, GL_DOMAIN,
GL_COLOR_BUFFER_BIT, GL_FRONT_LEFT, GL_BACK_LEFT, GL_AUX0, GL_NONE, GL_V2F, GL_CURRENT_BIT, GL_ALL_ATTRIB_BITS";

/// Run `exe SEED CALLS` with a time limit: `Err` with what went wrong.
fn run_seed(exe: &Path, seed: u64, calls: u64, limit: Duration) -> Result<(), String> {
    let mut child = Command::new(exe)
        .arg(seed.to_string())
        .arg(calls.to_string())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| e.to_string())?;
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("seed {seed}: no end after {limit:?} (a hang)"));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    let (stdout, stderr) = (String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    let tail = |s: &str| s.lines().rev().take(5).collect::<Vec<_>>().join(" | ");
    if !status.success() {
        return Err(format!("seed {seed}: {status}; stdout: {}; stderr: {}", tail(&stdout), tail(&stderr)));
    }
    if let Some(line) = stderr.lines().find(|l| l.contains("internal error")) {
        return Err(format!("seed {seed}: {line}"));
    }
    let Some(rest) = stdout.lines().find_map(|l| l.strip_prefix(&format!("ok {calls} calls, "))) else {
        return Err(format!("seed {seed}: {}", tail(&stdout)));
    };
    // A fuzzer whose calls nearly all fail their first check tests little.
    let clean: u64 = rest.split_whitespace().next().and_then(|n| n.parse().ok()).unwrap_or(0);
    if clean * 5 < calls {
        return Err(format!("seed {seed}: only {clean} of {calls} calls without error"));
    }
    Ok(())
}

#[test]
fn random_calls_never_crash_hang_or_panic() {
    let lib = cargo_build(&["--lib"]);
    let header = std::fs::read_to_string(root().join("include/GL/gl.h")).expect("GL/gl.h");
    let (protos, enums) = parse_header(&header);
    assert!(protos.len() > 500, "only {} prototypes parsed from GL/gl.h", protos.len());
    assert!(protos.iter().any(|p| p.name == "glTexImage2D" && p.params.len() == 9));
    let dir = lib.join("fuzz");
    std::fs::create_dir_all(&dir).unwrap();
    let source = dir.join("calls.c");
    std::fs::write(&source, driver(&protos, &enums)).unwrap();
    let exe = dir.join("calls");
    common::run(
        Command::new("cc")
            .args(["-O1", "-w"])
            .arg(&source)
            .arg(format!("-I{}", root().join("include").display()))
            .arg("-o")
            .arg(&exe)
            .arg(format!("-L{}", lib.display()))
            .arg(format!("-Wl,-rpath,{}", lib.display()))
            .args(["-lgerel", "-lm"]),
    );
    let number = |var: &str, default: u64| std::env::var(var).ok().and_then(|v| v.parse().ok()).unwrap_or(default);
    let (seeds, calls) = (number("GEREL_FUZZ_SEEDS", 10), number("GEREL_FUZZ_CALLS", 30_000));
    let failures: Vec<String> =
        (1..=seeds).filter_map(|seed| run_seed(&exe, seed, calls, Duration::from_secs(120)).err()).collect();
    assert!(failures.is_empty(), "{} of {seeds} seeds failed:\n{}", failures.len(), failures.join("\n"));
}
