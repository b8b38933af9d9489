//! Process start → first frame, and peak memory, of the lecture's `light.c`:
//! built once against gerel and once against Mesa (the system's libGLU, the
//! reference GLUT over libOSMesa), each run headless for one frame, the runs
//! interleaved. The time is from `spawn` until the process has written its
//! PNG and exited; the memory is the kernel's peak resident set (`wait4`),
//! which starts from the spawning process's own size (the child shares its
//! memory until `exec`): so this runs first, while the benchmark is small, and
//! the table gives that floor — a value at the floor means "at most this".

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// One build of the program.
struct Build {
    name: &'static str,
    exe: PathBuf,
    driver: Option<&'static str>,
}

/// Both builds of light.c in `out`; `None` (with a line on stderr) if the tools are missing.
fn builds(out: &Path) -> Option<Vec<Build>> {
    let light = crate::programs::build(out, &|stem| stem == "light").pop()?;
    Some(vec![
        Build { name: "gerel", exe: light.gerel, driver: None },
        Build { name: "Mesa llvmpipe", exe: light.mesa, driver: Some("llvmpipe") },
    ])
}

/// One run: milliseconds from spawn to exit, and peak RSS in MiB.
fn run_once(b: &Build, png: &Path) -> Option<(f64, f64)> {
    let mut cmd = Command::new(&b.exe);
    cmd.env("GEREL_HEADLESS", "1").env("GEREL_FRAMES", "1").env("GEREL_OUTPUT", png);
    if let Some(d) = b.driver {
        cmd.env("GALLIUM_DRIVER", d);
    }
    let start = Instant::now();
    let child = cmd.spawn().ok()?;
    let mut status = 0;
    // SAFETY: a zeroed rusage is valid; wait4 reaps the child we spawned.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    let ms = start.elapsed().as_secs_f64() * 1e3;
    (pid > 0 && libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0 && png.exists())
        .then_some((ms, usage.ru_maxrss as f64 / 1024.0))
}

/// The Markdown section, or `None` when the programs cannot be built or run.
pub fn section(out: &Path, runs: usize) -> Option<String> {
    let builds = builds(out)?;
    let mut samples: Vec<Vec<(f64, f64)>> = vec![Vec::new(); builds.len()];
    for k in 0..runs.max(1) {
        for (b, s) in builds.iter().zip(&mut samples) {
            let png = out.join(format!("light-{}-{k}.png", b.name.replace(' ', "_")));
            let _ = std::fs::remove_file(&png);
            s.push(run_once(b, &png)?);
        }
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let rows: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| (median(s.iter().map(|x| x.0).collect()), median(s.iter().map(|x| x.1).collect())))
        .collect();
    let floor = own_rss_mib();
    let mut md = format!(
        "\n## light.c: process start to first frame, and peak memory\n\n{runs} runs each, interleaved; one \
         headless frame, PNG written, process exited.\n\n| renderer | start → first frame (ms, median) | × faster \
         than Mesa | peak RSS (MiB, median) | of Mesa's |\n|---|---|---|---|---|\n"
    );
    let note = format!(
        "\nPeak RSS counts from the measuring process's own size, {floor:.1} MiB when it spawned them: \
         a value at that floor means at most that much.\n"
    );
    let (mesa_ms, mesa_mb) = rows[1];
    for (b, (ms, mb)) in builds.iter().zip(&rows) {
        md += &format!("| {} | {ms:.1} | {:.2}× | {mb:.1} | {:.2}× |\n", b.name, mesa_ms / ms, mb / mesa_mb);
    }
    Some(md + &note)
}

/// This process's resident set now (`VmRSS`), in MiB.
fn own_rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let kb = status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next()?.parse::<f64>().ok())
        .unwrap_or(0.0);
    kb / 1024.0
}
