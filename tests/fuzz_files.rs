//! Grammar-aware fuzzing of the files a user hands the tool: model files and road files, mutated
//! the ways such files go wrong — the slips a person makes (a line dropped, doubled or moved, a
//! number or a name changed, a character lost) and what a hostile or broken file holds (numbers
//! made extreme, expressions nested or chained deep, NUL and stray bytes, lines of megabytes,
//! values of the wrong type, TOML nested deep, truncation, and every element kind and
//! characteristic of the nonlinear spec with good and bad tables). Each case runs on a 256 KiB
//! stack and is either made into an FMU (its definition, both modelDescriptions, an instance
//! whose parameters read back finite and that steps under a moving road) or refused with a
//! diagnostic at a place in the file that stays short. `RIDEFMU_FUZZ_CASES` sets the number of
//! cases of each kind of file (10⁴ by default; more for a long run).
//!
//! The mutations are written here rather than taken from a fuzzing crate: `cargo fuzz` needs a
//! nightly toolchain and its own runner, and the point is the grammar (TOML, the model file's
//! keys, CSV, OpenCRG), which a byte-level engine would have to rediscover.

mod common;

use std::path::Path;

use common::{Lcg, example_files, scratch_dir};
use rayon::prelude::*;
use ridefmu_core::error::Error;
use ridefmu_core::road::measured::Measured;
use ridefmu_runtime::fmu::{Definition, Role};

/// The stack the cases run on: what importers give their worker threads.
const STACK: usize = 256 * 1024;
/// The longest message a refusal may print: the excerpt is bounded, and so is every quoted value.
const MAX_MESSAGE: usize = 3000;

fn cases() -> usize {
    std::env::var("RIDEFMU_FUZZ_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(10_000)
}

/// Runs `f` on a thread with a [`STACK`]-byte stack; an overflow aborts the test process.
fn on_small_stack<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    std::thread::scope(|s| std::thread::Builder::new().stack_size(STACK).spawn_scoped(s, f).unwrap().join().unwrap())
}

fn pick<'a>(rng: &mut Lcg, from: &[&'a str]) -> &'a str {
    from[rng.below(from.len() as u64) as usize]
}

/// Numbers where parsers and physics break: zeros, signs, the ends of f64, not-numbers,
/// integers past i64, hexadecimal, a number of many digits.
fn extreme(rng: &mut Lcg) -> String {
    let fixed = [
        "0",
        "-0",
        "0.0",
        "-1",
        "1e308",
        "-1e308",
        "1e-308",
        "5e-324",
        "1e400",
        "nan",
        "inf",
        "-inf",
        "99999999999999999999",
        "0x10",
        "1_000",
        "+1",
        ".5",
        "1.",
    ];
    if rng.chance(20) { "9".repeat(1 + rng.below(5000) as usize) } else { pick(rng, &fixed).to_string() }
}

/// An expression as a geometry coefficient or road position takes it, often beyond a limit.
fn expression(rng: &mut Lcg) -> String {
    let depth = [1, 15, 16, 17, 100, 20_000, 100_000][rng.below(7) as usize];
    match rng.below(8) {
        0 => format!("{}1{}", "(".repeat(depth), ")".repeat(depth)),
        1 => format!("{}1", "-".repeat(depth)),
        2 => format!("{}1", "1+".repeat(depth)),
        3 => format!("{}1", "(".repeat(depth)),
        4 => {
            pick(rng, &["1/0", "0/0", "body.mass * 1e308 * 10", "2^2", "1 ** 2", "nope + 1", "", "1 +", "1e999", "x[99999999999999999999]"])
                .to_string()
        }
        5 => format!("1 / ({} - {})", pick(rng, &["body.mass", "wheel.mass", "front.distance"]), pick(rng, &["body.mass", "1", "0"])),
        6 => format!("{}{}", extreme(rng), pick(rng, &[" * 2", "", " / 3", ")"])),
        _ => "é\u{0}\u{202e}1".to_string(),
    }
}

/// A value of some TOML type, deep nesting and long strings included.
fn toml_value(rng: &mut Lcg) -> String {
    let depth = [1, 10, 100, 1000, 100_000][rng.below(5) as usize];
    match rng.below(9) {
        0 => format!("{}{}", "[".repeat(depth), "]".repeat(depth)),
        1 => format!("{}1{}", "{a=".repeat(depth), "}".repeat(depth)),
        2 => pick(rng, &["true", "1979-05-27T07:32:00Z", "[]", "{}", "\"\"", "[1, \"a\"]", "{ rebound = 1 }"]).to_string(),
        3 => format!("\"{}\"", expression(rng)),
        4 => format!("\"{}\"", "x".repeat(1 + rng.below(300_000) as usize)),
        5 => characteristic(rng),
        _ => extreme(rng),
    }
}

/// A force table with `n` points: sorted or not, through the origin or not, forces rising or not.
fn table(rng: &mut Lcg, argument: &str) -> String {
    let n = [0, 1, 2, 3, 11, 1000, 1001, 5000][rng.below(8) as usize];
    let mut x: Vec<f64> = (0..n).map(|k| k as f64 - (n / 2) as f64).collect();
    let mut f: Vec<f64> = x.iter().map(|x| 1000.0 * x).collect();
    match rng.below(5) {
        0 => x.reverse(),
        1 => f.reverse(),
        2 => x.iter_mut().for_each(|v| *v += 0.5),
        3 if n > 2 => f[1] = f64::MAX,
        _ => {}
    }
    let list = |v: &[f64]| v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(", ");
    let extra = if rng.chance(10) { ", force2 = [1]" } else { "" };
    format!("{{ {argument} = [{}], force = [{}]{extra} }}", list(&x), list(&f))
}

/// A stiffness or damping as the nonlinear spec writes one.
fn characteristic(rng: &mut Lcg) -> String {
    match rng.below(4) {
        0 => format!("{{ rebound = {}, compression = {} }}", extreme(rng), pick(rng, &["1200", "-5", "0", "nan"])),
        1 => table(rng, "velocity"),
        2 => table(rng, "extension"),
        _ => extreme(rng),
    }
}

/// An `[[elements]]` entry of any kind, over coordinates the seed may or may not have.
fn element(rng: &mut Lcg) -> String {
    let kind = pick(rng, &["suspension", "tire", "bumpstop", "spring", "anti-roll", "damper", "\u{0}"]);
    let coordinate = pick(rng, &["body.z", "wheel.z", "body.pitch", "front.left.wheel.z", "nope.z"]);
    let mut text = format!(
        "\n[[elements]]\nname = \"fuzz{}\"\nkind = \"{kind}\"\ngeometry = {{ \"{coordinate}\" = {} }}\n",
        rng.below(1000),
        if rng.chance(50) { "1".to_string() } else { format!("\"{}\"", expression(rng)) }
    );
    for (key, chance) in [("stiffness", 80), ("damping", 50), ("clearance", 30), ("liftoff", 30), ("staticLoad", 20), ("road", 40)] {
        if rng.chance(chance) {
            let value = match key {
                "stiffness" | "damping" => characteristic(rng),
                "liftoff" => pick(rng, &["true", "false", "\"yes\""]).to_string(),
                "road" => pick(rng, &["\"road\"", "\"front.left\"", "\"nowhere\""]).to_string(),
                _ => extreme(rng),
            };
            text += &format!("{key} = {value}\n");
        }
    }
    text
}

/// A byte offset of `text` at a character boundary.
fn boundary(text: &str, rng: &mut Lcg) -> usize {
    text.floor_char_boundary(rng.below(text.len() as u64 + 1) as usize)
}

/// One mutation of a model file.
fn mutate_model(text: &str, rng: &mut Lcg) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    // The `key = value` lines, where values are replaced.
    let assignments: Vec<usize> = (0..lines.len()).filter(|&k| lines[k].contains(" = ") && !lines[k].starts_with('#')).collect();
    if assignments.is_empty() {
        // What an earlier mutation left of the file has nothing left to change.
        return text.to_string() + &element(rng);
    }
    let at = rng.below(lines.len() as u64) as usize;
    let assignment = assignments[rng.below(assignments.len() as u64) as usize];
    let key = lines[assignment].split(" = ").next().unwrap_or("").to_string();
    match rng.below(14) {
        12 => {
            // A quoted name changed to another name a model file has.
            let names = ["body.z", "wheel.z", "road", "tire", "suspension", "body.mass", "wheel", "body", "start", "x y"];
            let line = &lines[at];
            if let (Some(a), Some(b)) = (line.find('"'), line.rfind('"'))
                && b > a
            {
                lines[at] = format!("{}\"{}\"{}", &line[..a], pick(rng, &names), &line[b + 1..]);
            }
        }
        13 => {
            // A character dropped.
            let mut line = lines[at].clone();
            if let Some((k, _)) = line.char_indices().nth(rng.below(line.chars().count().max(1) as u64) as usize) {
                line.remove(k);
            }
            lines[at] = line;
        }
        0 => lines[assignment] = format!("{key} = {}", extreme(rng)),
        1 => lines[assignment] = format!("{key} = \"{}\"", expression(rng)),
        2 => lines[assignment] = format!("{key} = {}", toml_value(rng)),
        3 => {
            let mut bytes = lines[at].clone();
            let i = bytes.floor_char_boundary(rng.below(bytes.len() as u64 + 1) as usize);
            bytes.insert(i, pick(rng, &["\u{0}", "\u{feff}", "\u{fffd}", "\r", "\t", "\"", "[", "'"]).chars().next().unwrap());
            lines[at] = bytes;
        }
        4 => lines[at] += &pick(rng, &[" ", "1", "# ", "x"]).repeat(1 + rng.below(300_000) as usize),
        5 => lines.insert(at, lines[at].clone()),
        6 => {
            lines.remove(at);
        }
        7 => {
            let other = rng.below(lines.len() as u64) as usize;
            lines.swap(at, other);
        }
        8 => lines.push(element(rng)),
        9 => lines.push(format!("gravity = {}", pick(rng, &["9.81", "0", "-9.81", "nan", "1e308", "\"g\""]))),
        10 => {
            // A whole entry repeated: duplicate names and coordinates.
            let start = (0..=at).rev().find(|&k| lines[k].starts_with("[[")).unwrap_or(0);
            let end = (start + 1..lines.len()).find(|&k| lines[k].starts_with("[[")).unwrap_or(lines.len());
            let block = lines[start..end].to_vec();
            lines.extend(block);
        }
        _ => {
            let joined = lines.join("\n");
            return joined[..boundary(&joined, rng)].to_string();
        }
    }
    lines.join("\n")
}

/// A refusal as a user sees it: a short message that names the file.
fn check_refusal(message: &str, file: &str, case: &str) {
    let start = |text: &str| text[..text.floor_char_boundary(300)].to_string();
    assert!(message.len() <= MAX_MESSAGE, "a refusal of {} bytes: {}… for case {}", message.len(), start(message), start(case));
    assert!(message.contains(file), "a refusal that does not name the file: {message}");
}

/// An accepted model made into an FMU, in process: both modelDescriptions (well-formed XML), an
/// instance whose parameters read back finite, and steps under a moving road, each taken or
/// refused with a message. Whether it was packaged: a model that is not physical at the values
/// its structure is probed at is refused, with a message that says so.
fn package(definition: &Definition) -> bool {
    let descriptions = [
        ridefmu_runtime::fmi2::description::model_description(definition),
        ridefmu_runtime::fmi3::description::model_description(definition),
    ];
    if let Some(Err(refusal)) = descriptions.iter().find(|d| d.is_err()) {
        let message = refusal.to_string();
        assert!(message.len() <= MAX_MESSAGE && message.starts_with("packaging"), "{message}");
        return false;
    }
    for xml in descriptions.into_iter().flatten() {
        let mut reader = quick_xml::Reader::from_str(&xml);
        while !matches!(reader.read_event().expect("well-formed XML"), quick_xml::events::Event::Eof) {}
        assert!(xml.contains(&definition.table.guid));
    }
    let table = &definition.table;
    let mut unit = definition.instantiate();
    for (v, slot) in table.slots.iter().enumerate() {
        if let Role::Parameter(_) = slot.role {
            let value = unit.real(slot.role);
            assert!(value.is_finite(), "{} = {value}", table.variables[v].name);
        }
    }
    if unit.initialize().is_err() {
        return true;
    }
    let inputs = table.variables.iter().filter(|v| matches!(v.role, Role::Input(_))).count();
    for k in 0..20 {
        let changes: Vec<(Role, f64)> = (0..inputs).map(|i| (Role::Input(i), 0.01 * (k as f64 * 0.3 + i as f64).sin())).collect();
        unit.set_reals(&changes).expect("finite inputs");
        if let Err(e) = unit.step(k as f64 * 0.01, if k < 10 { 0.01 } else { 0.05 }) {
            assert!(!e.to_string().is_empty());
            break;
        }
    }
    true
}

#[test]
fn mutated_model_files_make_fmus_or_are_refused_on_a_small_stack() {
    let mut seeds: Vec<(String, String)> = ridefmu_core::models::FILES.iter().map(|(n, t)| (format!("{n}.toml"), t.to_string())).collect();
    seeds.extend(
        example_files().iter().map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read_to_string(p).unwrap())),
    );
    // The mutants in order from one seed, then run on every core, each core's thread with the
    // small stack: the counts are the same as one by one.
    let mut rng = Lcg(29);
    let mutants: Vec<(String, String)> = (0..cases())
        .map(|case| {
            let (name, text) = &seeds[rng.below(seeds.len() as u64) as usize];
            let mut mutated = mutate_model(text, &mut rng);
            for _ in 0..rng.below(3) {
                mutated = mutate_model(&mutated, &mut rng);
            }
            (format!("fuzz{case}-{name}"), mutated)
        })
        .collect();
    let pool = rayon::ThreadPoolBuilder::new().stack_size(STACK).build().unwrap();
    let accepted: usize = pool.install(|| {
        mutants
            .par_iter()
            .map(|(file, text)| match Definition::from_resource(file, text) {
                Ok(definition) => usize::from(package(&definition)),
                Err(Error::ModelFile(d)) => {
                    assert!(d.line >= 1 && d.line <= text.lines().count() + 1, "{d:?}");
                    check_refusal(&Error::ModelFile(d).to_string(), file, text);
                    0
                }
                Err(other) => panic!("a refusal without a place in {file}: {other}"),
            })
            .sum()
    });
    let refused = mutants.len() - accepted;
    println!("model files: {accepted} made into FMUs, {refused} refused");
    // Most mutations break a file, and enough leave it valid: both paths ran.
    assert!(accepted > cases() / 20 && refused > cases() / 2, "{accepted} accepted, {refused} refused");
}

/// The seed road files: a CSV of both tracks and an OpenCRG file of three long sections.
fn road_seeds() -> Vec<(&'static str, String)> {
    let csv = (0..40).fold("distance,left,right\n# m\n".to_string(), |s, k| {
        s + &format!("{}, {:.4}, {:.4}\n", 0.5 * k as f64, 0.01 * (k as f64).sin(), 0.01 * (k as f64).cos())
    });
    let mut crg = "$CT\nfuzz\n$ROAD_CRG\nREFERENCE_LINE_START_U = 0.0\nREFERENCE_LINE_INCREMENT = 0.5\n$\n$KD_Definition\n#:KRBI\nD:long section at v = -0.5,m\nD:long section at v = 0.0,m\nD:long section at v = 0.5,m\n$\n$$$$\n".to_string();
    crg = crg.replace("#:KRBI", "#:LDFI");
    for k in 0..30 {
        crg += &format!("{:>20.10}{:>20.10}{:>20.10}\n", 0.01 * k as f64, -0.01 * k as f64, 0.002 * k as f64);
    }
    vec![("road.csv", csv), ("road.crg", crg)]
}

/// One mutation of a road file, as bytes: numbers, fields and lines damaged, or bytes that are
/// not text.
fn mutate_road(text: &str, rng: &mut Lcg) -> Vec<u8> {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let at = rng.below(lines.len() as u64) as usize;
    match rng.below(9) {
        0 => {
            let fields: Vec<String> = lines[at].split(',').map(|f| if rng.chance(50) { extreme(rng) } else { f.to_string() }).collect();
            lines[at] = fields.join(",");
        }
        1 => lines[at] = lines[at].replacen(char::is_numeric, &extreme(rng), 1),
        2 => lines[at] += &pick(rng, &[",1", ",", " ", "9"]).repeat(1 + rng.below(50_000) as usize),
        3 => lines.insert(at, lines[at].clone()),
        4 => {
            lines.remove(at);
        }
        5 => {
            lines[at] = pick(
                rng,
                &[
                    "$",
                    "$$$$",
                    "#:LRFI",
                    "#:KDBI",
                    "D:reference line u,m",
                    "U:reference line u,m,0,inf",
                    "D:long section 3,m",
                    "D:long section at v = nan,m",
                    "LONG_SECTION_V_RIGHT = -1",
                    "REFERENCE_LINE_INCREMENT = 0",
                    "\u{0}",
                ],
            )
            .to_string()
        }
        6 => lines.truncate(at),
        7 => {
            let mut bytes = lines.join("\n").into_bytes();
            let i = rng.below(bytes.len() as u64) as usize;
            bytes[i] = [0u8, 0xff, 0xc3, b'\n', b','][rng.below(5) as usize];
            return bytes;
        }
        _ => lines.extend((0..rng.below(3000)).map(|k| format!("{}, 0.0, 0.0", 20.0 + k as f64))),
    }
    (lines.join("\n") + "\n").into_bytes()
}

#[test]
fn mutated_road_files_are_read_or_refused_on_a_small_stack() {
    let seeds = road_seeds();
    let folder = scratch_dir("fuzz-roads");
    for (name, text) in &seeds {
        let path = folder.join(name);
        std::fs::write(&path, text).unwrap();
        Measured::read(&path).unwrap_or_else(|e| panic!("the seed {name} is valid: {e}"));
    }
    let mut rng = Lcg(2029);
    let (mut read, mut refused) = (0, 0);
    for case in 0..cases() {
        let (name, text) = &seeds[case % seeds.len()];
        let path = folder.join(format!("case-{name}"));
        std::fs::write(&path, mutate_road(text, &mut rng)).unwrap();
        let outcome = on_small_stack(|| Measured::read(Path::new(&path)).map(|m| m.profiles(1.5)).map_err(|e| e.to_string()));
        match outcome {
            Ok((left, right)) => {
                assert!(left.values.iter().chain(&right.values).all(|v| v.is_finite()), "a road file read to a value not finite");
                read += 1;
            }
            Err(message) => {
                check_refusal(&message, &path.display().to_string(), "");
                refused += 1;
            }
        }
    }
    println!("road files: {read} read, {refused} refused");
    assert!(read > cases() / 20 && refused > cases() / 4, "{read} read, {refused} refused");
}
