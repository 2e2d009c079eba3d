//! docs/performance.md: what degree-0 assembly costs per node–element pair, and what the solve
//! costs in time and memory against the size of the mesh, measured in one run of
//! `radcol report --page performance` (or as a step of the full report).
//!
//! - Cost per pair: the rows of model 1's matrix by [`radiosity::Assembler`] (the loop the
//!   assemblers run), on the calling thread, for the methods analytic, lambert, stroud:3 and
//!   stroud:5; thread CPU time (`CLOCK_THREAD_CPUTIME_ID`, the better measure on a shared
//!   machine) and wall time per evaluated pair, and the ratio to Lambert's formula measured in
//!   the same run. Rows are taken in a scattered order until every row is done or a time
//!   budget is spent (the slow methods at large n are sampled; the page says how many pairs).
//! - The solve: `radcol solve 1 --k K --json` run as a child process (this binary), so that
//!   each size has its own peak resident set (the child's VmHWM, which it reports in its
//!   JSON); wall and CPU time (`wait4`), peak RSS against the matrix's bytes, the residual,
//!   and least-squares slopes against n.
//! - On paper: n = 65 536 and 10⁶ elements, extrapolated from the measured cost per pair and
//!   the measured time of one product with the matrix.

use super::machine_and_date;
use crate::radiosity::{self, Method};
use std::fmt::Write as _;
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Seconds of CPU time of the calling thread.
fn thread_cpu() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if rc != 0 {
        return f64::NAN;
    }
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

/// `/proc/loadavg`'s three load averages, or "unknown".
pub fn loadavg() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|| "unknown".into())
}

fn gcd(a: usize, b: usize) -> usize {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// A step through 0..n coprime to n, near n·0.618 (rows in a scattered order, so a sample
/// of the first rows covers the whole mesh).
fn scatter_step(n: usize) -> usize {
    let mut s = ((n as f64 * 0.618) as usize).max(1);
    while gcd(s, n) != 1 {
        s += 1;
    }
    s
}

/// One method at one size.
#[derive(Clone, Debug)]
pub struct Cost {
    pub method: Method,
    pub n: usize,
    /// Pairs evaluated in the timed pass, and all pairs of the matrix.
    pub pairs: usize,
    pub all_pairs: usize,
    pub ns_cpu: f64,
    pub ns_wall: f64,
    /// Σ of the entries evaluated (full passes only).
    pub sum: Option<f64>,
}

/// Time `method` on model 1 with n elements on this thread: passes over the rows in a
/// scattered order, each stopped once `budget` seconds of CPU are spent; the best of
/// `passes` passes.
pub fn cost(method: Method, n: usize, budget: f64, passes: usize) -> Result<Cost, String> {
    let k = ((n / 4) as f64).sqrt().round() as usize;
    if k == 0 || 4 * k * k != n {
        return Err(format!("n must be 4k², got {n}"));
    }
    let rects = crate::paper::models::model(1).ok_or("model 1")?;
    let elems = radiosity::mesh(&rects, k, &crate::paper::models::PAPER_PATTERN);
    let _ = crate::quadrature::gauss::gauss_legendre::<f64>(2);
    let asm = radiosity::Assembler::new(&elems, method);
    let mut a = vec![0.0; n * n];
    let step = scatter_step(n);
    let all_pairs = elems
        .iter()
        .map(|ei| elems.iter().filter(|ej| ej.surface != ei.surface).count())
        .sum::<usize>();
    let mut best: Option<Cost> = None;
    for _ in 0..passes.max(1) {
        let (c0, w0) = (thread_cpu(), Instant::now());
        let mut pairs = 0;
        let mut rows = 0;
        let mut i = 0;
        while rows < n {
            pairs += asm
                .row(i, &mut a[i * n..(i + 1) * n], None)
                .map_err(|e| e.to_string())?;
            rows += 1;
            i = (i + step) % n;
            if thread_cpu() - c0 >= budget {
                break;
            }
        }
        let (cpu, wall) = (thread_cpu() - c0, w0.elapsed().as_secs_f64());
        std::hint::black_box(&a);
        let c = Cost {
            method,
            n,
            pairs,
            all_pairs,
            ns_cpu: cpu * 1e9 / pairs.max(1) as f64,
            ns_wall: wall * 1e9 / pairs.max(1) as f64,
            sum: (rows == n).then(|| a.iter().sum()),
        };
        if best.as_ref().is_none_or(|b| c.ns_cpu < b.ns_cpu) {
            best = Some(c);
        }
    }
    best.ok_or_else(|| "no pass".into())
}

/// One `radcol solve` child.
#[derive(Clone, Debug)]
pub struct SolveRun {
    pub k: usize,
    pub n: usize,
    pub solver: String,
    pub matvecs: Option<u64>,
    pub plan_and_assemble: f64,
    pub solve: f64,
    pub wall: f64,
    pub cpu: f64,
    pub max_rss: u64,
    pub matrix: u64,
    pub residual: f64,
}

/// Run `exe solve 1 --k K --json [--solver S]`: its CPU time from `wait4`, its peak RSS
/// from its JSON.
pub fn solve_child(exe: &Path, k: usize, solver: Option<&str>) -> Result<SolveRun, String> {
    let mut cmd = std::process::Command::new(exe);
    cmd.args(["solve", "1", "--k", &k.to_string(), "--json"]);
    if let Some(s) = solver {
        cmd.args(["--solver", s]);
    }
    let t = Instant::now();
    let mut child = cmd
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    let mut out = String::new();
    if let Some(mut so) = child.stdout.take() {
        so.read_to_string(&mut out)
            .map_err(|e| format!("solve --k {k}: {e}"))?;
    }
    let mut status = 0;
    // SAFETY: rusage is plain data, zero-initialised; wait4 fills it for our own child.
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = child.id() as libc::pid_t;
    // SAFETY: pid is our unreaped child; both pointers are valid for the call.
    let rc = unsafe { libc::wait4(pid, &mut status, 0, &mut ru) };
    let wall = t.elapsed().as_secs_f64();
    if rc != pid {
        return Err(format!("solve --k {k}: wait4 failed"));
    }
    if !(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0) {
        return Err(format!("solve --k {k} failed (status {status})"));
    }
    let tv = |t: libc::timeval| t.tv_sec as f64 + 1e-6 * t.tv_usec as f64;
    let j: serde_json::Value =
        serde_json::from_str(&out).map_err(|e| format!("solve --k {k}: bad JSON: {e}"))?;
    let f = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    Ok(SolveRun {
        k,
        n: j["elements"].as_u64().unwrap_or(0) as usize,
        solver: j["solver"].as_str().unwrap_or("?").to_string(),
        matvecs: j["gmres"]["matvecs"].as_u64(),
        plan_and_assemble: f(&j["seconds"]["plan_and_assemble"]),
        solve: f(&j["seconds"]["solve"]),
        wall,
        cpu: tv(ru.ru_utime) + tv(ru.ru_stime),
        // the child's own high-water mark (VmHWM, fresh at exec); wait4's ru_maxrss also
        // counts the parent's high-water mark at the spawn, so it is only the fallback
        max_rss: j["peak_rss_bytes"]
            .as_u64()
            .unwrap_or(ru.ru_maxrss as u64 * 1024),
        matrix: j["memory"]["matrix"].as_u64().unwrap_or(0),
        residual: f(&j["residual_inf"]),
    })
}

/// Least-squares slope of log y against log x.
pub fn slope(pts: &[(f64, f64)]) -> f64 {
    let m = pts.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = pts.iter().map(|(x, y)| (x.ln(), y.ln())).unzip();
    let (mx, my) = (lx.iter().sum::<f64>() / m, ly.iter().sum::<f64>() / m);
    let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// The radcol binary to run the solves with: this process if it is radcol, else
/// `RADCOL_BIN`; None (the solve rows are skipped) otherwise, e.g. in a test harness.
pub fn radcol_exe() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("RADCOL_BIN") {
        return Some(PathBuf::from(p));
    }
    let me = std::env::current_exe().ok()?;
    (me.file_stem()? == "radcol").then_some(me)
}

const MB: f64 = 1e6;
const GIB: f64 = (1u64 << 30) as f64;

/// Write docs/performance.md under `dir`; `detail` gets a message per measurement. `exe`:
/// the radcol binary for the solve rows (None: skipped, said on the page).
pub fn write_page(
    dir: &Path,
    exe: Option<&Path>,
    quick: bool,
    detail: &mut dyn FnMut(&str),
) -> Result<String, String> {
    let t0 = Instant::now();
    let load0 = loadavg();
    let cmd = format!(
        "radcol report --page performance --out {}{}",
        dir.display(),
        if quick { " --quick" } else { "" }
    );
    let mut md = String::new();
    writeln!(
        md,
        "# Performance: degree-0 assembly and the solve at scale\n\n\
         Generated by `{cmd}` on {} (radcol {}). Load average (`/proc/loadavg`, 1, 5, 15 min) \
         at the start: {load0}{}. The machine may be shared: per-pair costs are quoted in the \
         thread's CPU time beside the wall time, and only ratios measured in this one run are \
         compared.\n",
        machine_and_date(),
        env!("CARGO_PKG_VERSION"),
        if quick {
            " — **quick run: small sizes only, for tests**"
        } else {
            ""
        }
    )
    .ok();
    md.push_str(ROUTES);

    // ---- cost per pair
    let sizes: &[usize] = if quick {
        &[64, 256]
    } else {
        &[256, 1024, 4096]
    };
    let budget = if quick { 0.05 } else { 2.0 };
    let methods = [
        Method::Analytic,
        Method::Lambert,
        Method::Stroud(3),
        Method::Stroud(5),
    ];
    let mut costs: Vec<Cost> = Vec::new();
    for &n in sizes {
        for m in methods {
            detail(&format!("cost per pair: {m}, n = {n}"));
            // the full passes (analytic, lambert) twice, the sampled ones once
            let passes = if matches!(m, Method::Stroud(_)) { 1 } else { 2 };
            costs.push(cost(m, n, budget, passes)?);
        }
    }
    writeln!(
        md,
        "## Cost per node–element pair (model 1, one thread)\n\n\
         [`radiosity::Assembler`] fills model 1's rows on one thread (the loop `radcol assemble` \
         and the paper's tables run, without the thread pool); pairs are the node–element pairs \
         on different surfaces (n²/2, the ones evaluated). Rows are taken in a scattered order \
         until all are done or {budget} s of CPU are spent; the best of two full passes for \
         analytic and lambert. ns per pair: thread CPU / wall.\n"
    )
    .ok();
    writeln!(
        md,
        "| n | method | pairs timed | ns per pair (CPU / wall) | CPU ratio to lambert |"
    )
    .ok();
    writeln!(md, "|---|---|---|---|---|").ok();
    let find = |m: Method, n: usize| costs.iter().find(|c| c.method == m && c.n == n);
    for c in &costs {
        let lam = find(Method::Lambert, c.n).map_or(f64::NAN, |l| l.ns_cpu);
        let timed = if c.pairs == c.all_pairs {
            format!("all {}", c.pairs)
        } else {
            format!(
                "{} of {} ({:.1} %)",
                c.pairs,
                c.all_pairs,
                100.0 * c.pairs as f64 / c.all_pairs as f64
            )
        };
        writeln!(
            md,
            "| {} | {} | {timed} | {:.0} / {:.0} | {:.2} |",
            c.n,
            c.method,
            c.ns_cpu,
            c.ns_wall,
            c.ns_cpu / lam
        )
        .ok();
    }
    writeln!(md).ok();
    for &n in sizes {
        let (Some(a), Some(l), Some(s3)) = (
            find(Method::Analytic, n),
            find(Method::Lambert, n),
            find(Method::Stroud(3), n),
        ) else {
            continue;
        };
        let agree = match (a.sum, l.sum) {
            (Some(x), Some(y)) => format!(
                "; Σ I_ij analytic {x:.16e}, lambert {y:.16e} (relative difference {:.1e})",
                ((x - y) / x).abs()
            ),
            _ => String::new(),
        };
        writeln!(
            md,
            "- n = {n}: analytic / lambert = {:.2} (CPU; wall {:.2}); stroud:3 / analytic = {:.1} (CPU; wall {:.1}){agree}.",
            a.ns_cpu / l.ns_cpu,
            a.ns_wall / l.ns_wall,
            s3.ns_cpu / a.ns_cpu,
            s3.ns_wall / a.ns_wall
        )
        .ok();
    }
    writeln!(md).ok();
    md.push_str(C_BASELINE);

    // ---- the solve at scale
    let ks: &[usize] = if quick { &[4, 8] } else { &[8, 16, 32, 64] };
    writeln!(
        md,
        "## The solve at scale (model 1, `radcol solve 1 --k K --json`, one process per size)\n"
    )
    .ok();
    md.push_str(SOLVER_TEXT);
    let mut runs = Vec::new();
    match exe {
        None => {
            writeln!(
                md,
                "(No radcol binary to run here — the page was written from a test harness — so \
                 the solve rows are left out; `radcol report --page performance` runs them.)\n"
            )
            .ok();
        }
        Some(exe) => {
            for &k in ks {
                detail(&format!("solve, k = {k}"));
                runs.push(solve_child(exe, k, None)?);
            }
            // the other solver at one size: LU above its default range (the full page),
            // GMRES below it (quick)
            let (extra_k, extra) = if quick { (8, "gmres") } else { (32, "lu") };
            detail(&format!("solve, k = {extra_k}, {extra}"));
            runs.push(solve_child(exe, extra_k, Some(extra))?);
        }
    }
    if !runs.is_empty() {
        writeln!(
            md,
            "Wall time and CPU time (user + system, all threads, from `wait4`) of the child \
             process, its peak resident set (VmHWM, reported by the child) against the matrix's \
             bytes (8n²):\n"
        )
        .ok();
        writeln!(
            md,
            "| k | n | solver | plan + assembly (s) | solve (s) | wall (s) | CPU (s) | peak RSS (MB) | matrix (MB) | RSS / matrix | residual ‖Mb − E‖∞ |"
        )
        .ok();
        writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|").ok();
        for r in &runs {
            let solver = match r.matvecs {
                Some(m) => format!("{}, {m} products", r.solver),
                None => r.solver.clone(),
            };
            writeln!(
                md,
                "| {} | {} | {solver} | {:.3} | {:.3} | {:.2} | {:.2} | {:.1} | {:.1} | {:.2} | {:.1e} |",
                r.k,
                r.n,
                r.plan_and_assemble,
                r.solve,
                r.wall,
                r.cpu,
                r.max_rss as f64 / MB,
                r.matrix as f64 / MB,
                r.max_rss as f64 / r.matrix.max(1) as f64,
                r.residual
            )
            .ok();
        }
        let auto: Vec<&SolveRun> = runs
            .iter()
            .take(ks.len())
            .filter(|r| r.n >= if quick { 1 } else { 1024 })
            .collect();
        if auto.len() >= 2 {
            let fit = |f: &dyn Fn(&SolveRun) -> f64| {
                slope(&auto.iter().map(|r| (r.n as f64, f(r))).collect::<Vec<_>>())
            };
            let (a, b) = (auto[auto.len() - 2], auto[auto.len() - 1]);
            let last =
                |f: &dyn Fn(&SolveRun) -> f64| (f(b) / f(a)).ln() / (b.n as f64 / a.n as f64).ln();
            writeln!(
                md,
                "\nSlopes against n (least squares of the logarithms over n = {}…{}; in brackets \
                 the last step, n = {} → {}): CPU time n^{:.2} [{:.2}], wall time n^{:.2} [{:.2}], \
                 plan + assembly n^{:.2} [{:.2}], peak RSS n^{:.2} [{:.2}]. The assembly is n² \
                 pairs and the matrix n² entries: slopes near 2 mean no other term has taken over.\n",
                auto[0].n,
                b.n,
                a.n,
                b.n,
                fit(&|r| r.cpu),
                last(&|r| r.cpu),
                fit(&|r| r.wall),
                last(&|r| r.wall),
                fit(&|r| r.plan_and_assemble),
                last(&|r| r.plan_and_assemble),
                fit(&|r| r.max_rss as f64),
                last(&|r| r.max_rss as f64),
            )
            .ok();
        }
    }

    // ---- on paper
    let ns_pair = sizes
        .last()
        .and_then(|&n| find(Method::Analytic, n))
        .map_or(f64::NAN, |c| c.ns_cpu);
    let big = runs
        .iter()
        .filter(|r| r.matvecs.is_some())
        .max_by_key(|r| r.n);
    md.push_str(&on_paper(ns_pair, big));

    md.push_str(ACCURACY);
    writeln!(
        md,
        "\n(page generated in {:.0} s; load average at the end: {})",
        t0.elapsed().as_secs_f64(),
        loadavg()
    )
    .ok();
    let page = dir.join("performance.md");
    std::fs::write(&page, md).map_err(|e| format!("cannot write {}: {e}", page.display()))?;
    Ok("performance.md".into())
}

/// The extrapolation to 65 536 and 10⁶ elements from the measured analytic cost per pair
/// (`ns_pair`, one thread) and the largest GMRES run (its time per product with A).
fn on_paper(ns_pair: f64, big: Option<&SolveRun>) -> String {
    let mut md = String::new();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
    // bytes of A read per second by one product, from the largest GMRES run
    let bw = big.and_then(|r| {
        let m = r.matvecs? as f64;
        Some(m * 8.0 * (r.n as f64).powi(2) / r.solve)
    });
    writeln!(
        md,
        "## On paper: 65 536 and 10⁶ elements\n\n\
         Extrapolated from this run: the analytic route's {ns_pair:.0} ns of CPU per pair at the \
         largest n above, n²/2 evaluated pairs (model 1's share: pairs on the same surface are 0; \
         a closed room evaluates most of its n² pairs), {cores} cores, and {} per product with \
         the matrix (GMRES needs about 25 products for 1e-13 here, independent of n: the \
         system is a contraction with ‖K‖∞ ≈ 0.5).\n",
        bw.map_or("(no GMRES run on this page)".to_string(), |b| format!(
            "{:.1} GB/s of the matrix read",
            b / 1e9
        ))
    )
    .ok();
    writeln!(
        md,
        "| n | dense f64 matrix | f32 storage | assembly CPU (h) | assembly wall on {cores} cores (h) | 25 products (h) |"
    )
    .ok();
    writeln!(md, "|---|---|---|---|---|---|").ok();
    for (n, label) in [(65_536f64, "65 536"), (1e6, "10⁶")] {
        let bytes = 8.0 * n * n;
        let cpu = n * n / 2.0 * ns_pair * 1e-9;
        // without a GMRES run there is no measured bandwidth: say so, never print NaN
        let mv = bw.map_or("not measured".to_string(), |b| {
            format!("{:.2}", 25.0 * bytes / b / 3600.0)
        });
        writeln!(
            md,
            "| {label} | {:.0} GiB | {:.0} GiB | {:.2} | {:.2} | {mv} |",
            bytes / GIB,
            bytes / 2.0 / GIB,
            cpu / 3600.0,
            cpu / cores / 3600.0,
        )
        .ok();
    }
    md.push_str(ON_PAPER_TEXT);
    md
}

const ROUTES: &str = "## Routes of the degree-0 integral

`radcol assemble --method`:

| method | what it computes |
|---|---|
| `analytic` (default, also plan/solve/tables) | per pair the cheapest route that keeps f64 accuracy: collapsed Gauss rule of G from two diameters (distance lower bound; order from the Bernstein-ellipse estimate plus one, its constant measured against 256-bit values), below that Lambert's formula in the stable arrangement c_i = R_i × e_i when its a-posteriori bound ε·Σγ_i ≤ 1e-14·\\|I\\| holds, the Gauss rule from one diameter, otherwise the closed forms of the paper |
| `closed` | the closed forms (star / altitude split, H functions of (49)) for every pair |
| `lambert` | Lambert's point-to-polygon formula in plain f64 (R_i × R_{i+1}, atan2, vertices oriented once per element): the cost baseline |
| `stroud:MU` | composite 7-point rule over 4^μ subtriangles |

";

const C_BASELINE: &str =
    "### Lambert's formula in plain C (a measured note, not rerun by this page)

`scripts/lambert_c/run.sh` compiles `scripts/lambert_c/lambert.c` (`cc -O3`, glibc's atan2;
it meshes model 1 itself exactly as radcol does) and runs it beside `radcol assemble --method
lambert|analytic --threads 1 --repeat 5 --json` at n = 1024 and 4096, one thread, in one run
(the sums of the matrices agree to 1e-14). Measured 2026-12-18 on this machine type under load
(load average 9.0 before and after; best of 5; process CPU time has 10 ms resolution, so at
n = 1024 (0.04 s per pass) only the wall time is meaningful and the ratios use it; at
n = 4096 the CPU ratios, wall in brackets):

| n | C Lambert (ns CPU / wall) | radcol lambert | radcol analytic | lambert / C | analytic / C |
|---|---|---|---|---|---|
| 1024 | 77 / 77 | 76 / 81 | 95 / 111 | 1.05 (wall) | 1.44 (wall) |
| 4096 | 71 / 71 | 77 / 79 | 81 / 83 | 1.10 (1.11) | 1.15 (1.17) |

radcol's Lambert baseline used to cost 170–240 ns per pair, twice the C: it tested each
element's orientation per pair and took the compensated cross product of the geometry module,
whose fused multiply-adds are library calls on a target without FMA. It now orients the
vertices once per element and uses the textbook cross product, within about 10 % of the C.
The table before this note gives the analytic route's ratio to radcol's own baseline in this
page's run. Where the analytic route's time goes
(model 1, one thread, measured beside this page's run): its far pairs (96 % of the pairs at
n = 1024, 99.5 % at n = 4096) take a collapsed Gauss product rule of 60 nodes on average at
n = 1024 and 43 at n = 4096 (36–64 and 36–49 for most pairs; up to 16 × 16 between one and
two diameters), at about half a nanosecond per node; its near pairs the
stable Lambert sum with compensated heights (3 % at n = 1024), and the ill-conditioned ones
the closed forms, about 2.6 µs each (0.5 % of the pairs at n = 1024, an eighth of the route's
time there); Lambert's formula needs three atan2 per pair, but loses up to 7e-10 of relative accuracy
on these meshes (the accuracy table below).

";

const SOLVER_TEXT: &str = "Solver: LU up to 2048 unknowns (faer's partial-pivoting LU on \
the assembled matrix in place, with the contraction iteration as the check, run before the \
factors overwrite A; the residual then assembles A's rows again, one element at a time), \
restarted GMRES(40) on the matrix in place above (true residual at each restart, a-posteriori bound \
‖r‖∞/(1 − ‖K‖∞)); `--solver lu|gmres` to choose. Before any work the memory a system needs \
is compared with what is available (MemAvailable, cgroup limit): model 1 at k = 256 is refused \
at once, saying how much it needs and how large a mesh would fit. The same-surface half of \
model 1's matrix is never written, so its pages are never touched and the peak RSS can stay \
below the matrix's bytes.

";

const ON_PAPER_TEXT: &str = "
- n = 65 536 (k = 128): the dense f64 matrix does not fit on this machine (refused before any
  work, with that number). Routes: f32 storage of the far entries (half the bytes; f64 near-field
  blocks and iterative refinement against an f64 residual computed on the fly keep the answer
  f64-accurate), or low-rank far-field blocks (adaptive cross approximation of the smooth G
  between well-separated clusters of elements, storage O(n log n)), both keeping this page's
  assembly for the near field. The assembly's hours of CPU parallelise over rows perfectly.
- n = 10⁶: dense storage is 8 TB — only a distributed dense engine (ScaLAPACK-style, about a
  hundred nodes of 100 GB each, GMRES's products as distributed matrix–vector products) could
  hold it, and its assembly alone is the CPU-hours above. The route that serves it on one
  machine is hierarchical: an H-matrix or a fast multipole method for the far field (G is smooth
  and separable between well-separated clusters), memory of order n × (a few hundred) entries
  (≈ 10⁶ × 300 × 8 B ≈ 2.4 GB), with the exact near-field pairs from the analytic route and
  GMRES as the solver (the system is a contraction for ρ < 1, so its iteration count does not
  grow with n).

";

const ACCURACY: &str = "## Accuracy of the routes (against Lambert's formula at 256 bits)

`cargo test --release --test fast_route` (every pair, the route as shipped) and its ignored
survey (`cargo test --release --test fast_route -- --ignored`: sampled pairs of larger meshes):

survey (`cargo test --release --test fast_route -- --ignored --nocapture`: larger meshes,
every pair at n = 256 (models 1, 2) and n = 128, 160 (model 3), every 7th pair on the next
size, every 97th on the largest; measured 2026-12-18 with the route as shipped, a measured
note that this page does not rerun). Relative error against Lambert's formula at 256 bits on
Δ clipped by the node's tangent plane; “Lambert (compensated)” is the textbook formula with
the geometry module's compensated cross products, “baseline” the cost baseline `lambert`
above (textbook cross products):

| mesh | pairs checked | analytic route, worst | Lambert (compensated), worst | baseline, worst |
|---|---|---|---|---|
| models 1, 2 (n = 64), model 3 (n = 32, 40), every pair (the test itself) | 5 760 | 5.5e-15 | — | — |
| sweep collocation grid (1 284 cases, the grid's criterion, the test itself) | 1 284 | 1.3e-15 | — | — |
| model 1, n = 256 (every pair) | 32 768 | 7.2e-15 | 4.4e-12 | 6.8e-12 |
| model 2, n = 256 (every pair) | 32 768 | 5.2e-15 | 2.4e-13 | 2.0e-13 |
| model 3, n = 128 / 160 (every pair) | 10 240 / 16 384 | 1.7e-15 | 4.9e-14 | 7.1e-14 |
| model 1, n = 1024 (1 pair in 7) | 74 898 | 7.2e-15 | 4.3e-11 | 4.1e-11 |
| model 2, n = 1024 (1 in 7) | 74 898 | 5.2e-15 | 1.1e-12 | 1.4e-12 |
| model 3, n = 512 / 640 (1 in 7) | 23 405 / 37 449 | 6.7e-16 | 1.2e-13 | 3.7e-13 |
| model 1, n = 4096 (1 in 97) | 86 480 | 6.0e-15 | 2.2e-10 | 6.7e-10 |
| model 2, n = 4096 (1 in 97) | 86 480 | 5.2e-15 | 4.7e-12 | 3.2e-12 |
| model 3, n = 2048 / 2560 (1 in 97) | 27 025 / 43 240 | 7.5e-16 | 4.4e-13 | 1.3e-12 |

Every worst case of the analytic route at n ≥ 256 on models 1–2 is a pair it sends to the
closed forms; at n = 4096 99 % of the sampled pairs take the far-field rule, whose worst in
the survey is 1.1e-15. Its order is the Bernstein-ellipse estimate plus one, an estimate
with a measured constant: the same survey checks that the rule's error one and two orders
below the order taken stays below C·κ·ρ^(−2(m′−1)) + 1e-15 (ρ the ellipse parameter of the
distance ratio, κ the grazing factor), with C at most 1.52 up to n = 4096 (the test asks
C ≤ 10), so the order taken truncates at about 1.5e-16.

Where plain Lambert loses digits: far from the element (its edge terms cancel: error about
ε·d·perimeter/area) and for grazing pairs near the shared edge. Its stable arrangement
(R_i × e_i) keeps the terms accurate, and the measured error of the sum follows
0.3·ε·Σγ_i/|I| on models 1–3, which is what the a-posteriori test of the analytic route admits.

One pair of model 1 at n = 4096 (node 2043, element 2078) showed 1.7e-14 against the 256-bit
closed forms, while the f64 Gauss rule, the f64 closed forms and a 256-bit Gauss rule of order
20–40 agree with each other: the 256-bit closed-form route differs there by 1.66e-14 (reported
to the kernel numerics work); the reference here is therefore Lambert's formula at 256 bits.
";
