//! The command line as a user outside the checkout meets it.

use std::process::Command;

/// Bare `ridefmu` anywhere but its checkout prints the help, fails, and leaves the folder as
/// it was (it used to package every FMU into `./fmu`, over whatever was there).
#[test]
fn bare_ridefmu_outside_the_checkout_prints_help_and_writes_nothing() {
    let here = std::env::temp_dir().join(format!("ridefmu-bare-{}", std::process::id()));
    std::fs::create_dir_all(here.join("fmu")).unwrap();
    std::fs::write(here.join("fmu/mine.fmu"), b"a user's file").unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_ridefmu")).current_dir(&here).output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("Usage:") && stderr.contains("package"), "{stderr}");
    assert!(output.stdout.is_empty());
    let mut left: Vec<_> = walk(&here);
    left.sort();
    assert_eq!(left, [here.join("fmu"), here.join("fmu/mine.fmu")]);
    assert_eq!(std::fs::read(here.join("fmu/mine.fmu")).unwrap(), b"a user's file");
    std::fs::remove_dir_all(&here).unwrap();
}

fn walk(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            found.extend(walk(&path));
        }
        found.push(path);
    }
    found
}

/// A model file with a nonlinear element packages into an FMU with its event indicators; the
/// analyses that serve its linearization say so first (and in the JSON), the others refuse it
/// by name.
#[test]
fn a_nonlinear_model_packages_and_the_analyses_say_they_linearize_it() {
    let here = std::env::temp_dir().join(format!("ridefmu-nonlinear-{}", std::process::id()));
    std::fs::create_dir_all(&here).unwrap();
    let text = include_str!("../crates/core/src/models/QuarterCar2DOF.toml")
        .replace("stiffness = 10000", "stiffness = 10000\ndamping = { rebound = 3000, compression = 1000 }");
    std::fs::write(here.join("car.toml"), text).unwrap();
    let run = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_ridefmu")).args(args).current_dir(&here).output().unwrap();
    let packaged = run(&["package", "--model", "car.toml", "--out", "out", "--platform", "linux64"]);
    assert!(packaged.status.success(), "{}", String::from_utf8_lossy(&packaged.stderr));
    let mut archive = zip::ZipArchive::new(std::fs::File::open(here.join("out/QuarterCar2DOF.fmu")).unwrap()).unwrap();
    let description = std::io::read_to_string(archive.by_name("modelDescription.xml").unwrap()).unwrap();
    // The damper's one kink, at zero extension rate.
    assert!(description.contains(r#"numberOfEventIndicators="1""#), "{description}");
    assert!(description.contains(r#"name="suspension.damping.kink[1]""#), "{description}");
    let ride = ["ride", "car.toml", "--road-class", "C", "--speed", "80km/h"];
    for analysis in [&["modes", "car.toml"][..], &ride, &["random", "car.toml"]] {
        let output = run(analysis);
        assert!(output.status.success(), "{analysis:?}: {}", String::from_utf8_lossy(&output.stderr));
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(stdout.starts_with("everything below linearized about the static equilibrium: suspension at"), "{stdout}");
        let json: serde_json::Value = serde_json::from_slice(&run(&[analysis, &["--json"]].concat()).stdout).unwrap();
        assert_eq!(json["linearized"], true, "{analysis:?}");
    }
    // harmonic's steady state is the linearization's, its run the model itself.
    let harmonic = ["harmonic", "car.toml", "--wavelength", "10", "--speed", "10", "--duration", "2"];
    let output = run(&harmonic);
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.starts_with("the steady state linearized about") && stdout.contains("the run tail is the model itself"), "{stdout}");
    let json: serde_json::Value = serde_json::from_slice(&run(&[&harmonic[..], &["--json"]].concat()).stdout).unwrap();
    assert_eq!(json["linearized"], true);
    let sweep = run(&[
        "sweep",
        "car.toml",
        "--road-class",
        "C",
        "--speed",
        "80km/h",
        "--vary",
        "suspension.damping.rebound=1000..4000",
        "--grid",
        "3",
    ]);
    let stdout = String::from_utf8_lossy(&sweep.stdout);
    assert!(sweep.status.success(), "{}", String::from_utf8_lossy(&sweep.stderr));
    assert!(stdout.starts_with("every design linearized about"), "{stdout}");
    // compare runs control laws on the linear model's carpet: refused by name.
    let compare = run(&["compare", "car.toml"]);
    let stderr = String::from_utf8_lossy(&compare.stderr);
    assert!(!compare.status.success());
    assert!(stderr.contains("element suspension is nonlinear") && stderr.contains("`ridefmu simulate` runs it"), "{stderr}");
    std::fs::remove_dir_all(&here).unwrap();
}

/// The issue's new user: a 15 cm bump at 50 km/h. The nonlinear quarter car sits on its bump
/// stop and its wheel leaves the road, and the summary says so, with the time of each; the
/// tire never pulls (its dynamic load stays at or above minus its static load).
#[test]
fn simulate_counts_bump_stop_hits_and_time_in_the_air() {
    let here = std::env::temp_dir().join(format!("ridefmu-nonlinear-simulate-{}", std::process::id()));
    std::fs::create_dir_all(&here).unwrap();
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/models/QuarterCarNonlinear.toml");
    let run = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_ridefmu")).args(args).current_dir(&here).output().unwrap();
    // The road unit a user packages beside the car (linux64 only: this test runs here).
    let road = run(&["package", "Road", "--out", "fmu", "--platform", "linux64"]);
    assert!(road.status.success(), "{}", String::from_utf8_lossy(&road.stderr));
    let output =
        run(&["simulate", "--model", file, "--road", "bump", "--set", "bump.height=0.15", "--duration", "3", "--json", "--out", "run.csv"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let (tire, stop) = (&json["summary"]["tire.force"], &json["summary"]["bumpstop.force"]);
    assert!(tire["liftoff_count"].as_u64().unwrap() >= 1 && tire["airborne_time"].as_f64().unwrap() > 0.01, "{json}");
    assert!(stop["contact_count"].as_u64().unwrap() >= 1 && stop["contact_time"].as_f64().unwrap() > 0.01, "{json}");
    let csv = std::fs::read_to_string(here.join("run.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let column = header.iter().position(|h| *h == "tire.force").unwrap();
    let static_load = (248.7 + 38.0) * 9.80665;
    let least = csv.lines().skip(1).map(|l| l.split(',').nth(column).unwrap().parse::<f64>().unwrap()).fold(f64::INFINITY, f64::min);
    assert!((least + static_load).abs() <= 1e-9 * static_load, "least dynamic load {least} N, static load {static_load} N");
    std::fs::remove_dir_all(&here).unwrap();
}

/// The issue's check of `ride --equivalent`: on a class C road at 80 km/h the Gaussian
/// equivalent linearization of the nonlinear quarter car gives the RMS body acceleration and
/// dynamic tire load of a 600 s `simulate` run of the model itself within 5 % (the sampling
/// error of such a run is about 1 %).
#[test]
fn the_equivalent_linearization_rides_as_a_long_simulation() {
    let here = std::env::temp_dir().join(format!("ridefmu-equivalent-{}", std::process::id()));
    std::fs::create_dir_all(&here).unwrap();
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/models/QuarterCarNonlinear.toml");
    let run = |args: &[&str]| {
        let output = Command::new(env!("CARGO_BIN_EXE_ridefmu")).args(args).current_dir(&here).output().unwrap();
        assert!(output.status.success(), "{args:?}: {}", String::from_utf8_lossy(&output.stderr));
        output.stdout
    };
    run(&["package", "Road", "--out", "fmu", "--platform", "linux64"]);
    let road = ["--speed", "80km/h", "--json"];
    let ride = |extra: &[&str]| -> serde_json::Value {
        serde_json::from_slice(&run(&[&["ride", "--model", file, "--road-class", "C"], &road[..], extra].concat())).unwrap()
    };
    let equivalent = ride(&["--equivalent"]);
    let iterations = equivalent["equivalent_linearization"]["iterations"].as_u64().unwrap();
    assert!((2..200).contains(&iterations), "{equivalent}");
    let simulated: serde_json::Value = serde_json::from_slice(&run(&[
        &["simulate", "--model", file, "--road", "iso8608:C", "--duration", "600", "--settle", "5"],
        &road[..],
    ]
    .concat()))
    .unwrap();
    for output in ["body.a", "tire.force"] {
        let truth = simulated["summary"][output]["rms"].as_f64().unwrap();
        let rms = |j: &serde_json::Value| j["metrics"][output]["rms"].as_f64().unwrap();
        let error = (rms(&equivalent) - truth).abs() / truth;
        assert!(error < 0.05, "{output}: equivalent {} against simulated {truth} ({error})", rms(&equivalent));
    }
    std::fs::remove_dir_all(&here).unwrap();
}

/// What a user's mistake or an extreme value once panicked on (a panic is exit status 101)
/// ends in a refusal that names it: a model file of another unit, a car without roads or
/// without `body.a`, a model that overflows at the values packaging probes it at, a sweep too
/// large to hold, a speed out of range, a step or a road that overflows, an FMU folder with
/// another car under the model's name. A point of 1e305 × the body's bounce once hung the
/// balancing; it must end.
#[test]
fn mistakes_and_extreme_values_are_refused_by_name() {
    let here = std::env::temp_dir().join(format!("ridefmu-mistakes-{}", std::process::id()));
    std::fs::create_dir_all(&here).unwrap();
    let quarter = include_str!("../crates/core/src/models/QuarterCar2DOF.toml");
    let files = [
        ("road.toml", "unit = \"Road\"\n".to_string()),
        ("noroad.toml", "name = \"NoRoad\"\n[[coordinates]]\nbody = \"body\"\nmotion = \"bounce\"\ninertia = { default = 100 }\n[[elements]]\nname = \"suspension\"\nkind = \"suspension\"\ngeometry = { \"body.z\" = 1 }\nstiffness = 10000\ndamping = 100\n".to_string()),
        ("nobody.toml", quarter.replace("body = \"body\"", "body = \"chassis\"").replace("\"body.z\"", "\"chassis.z\"")),
        ("blowup.toml", format!("{quarter}\n[[parameters]]\nname = \"x\"\ndefault = 0.01\nunit = \"1\"\n\n[[points]]\nname = \"seat\"\ngeometry = {{ \"body.z\" = \"1e307 * {}\" }}\n", vec!["x"; 40].join("*"))),
        ("bigseat.toml", format!("{}\n[[points]]\nname = \"seat\"\ngeometry = {{ \"body.z\" = 1e305 }}\n", include_str!("../crates/core/src/models/BicycleCar.toml").replace("name = \"BicycleCar\"", "name = \"BigSeat\""))),
        ("high.csv", "0,1e305\n1000,1e305\n".to_string()),
        ("squares.csv", "0,1e303\n1000,1e303\n".to_string()),
    ];
    for (name, text) in &files {
        std::fs::write(here.join(name), text).unwrap();
    }
    let run = |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_ridefmu")).args(args).current_dir(&here).output().unwrap();
    for platform_unit in ["Road", "QuarterCar2DOF", "HalfCar"] {
        let packaged = run(&["package", platform_unit, "--out", "fmu", "--platform", "linux64"]);
        assert!(packaged.status.success(), "{}", String::from_utf8_lossy(&packaged.stderr));
    }
    std::fs::create_dir_all(here.join("stale")).unwrap();
    std::fs::copy(here.join("fmu/Road.fmu"), here.join("stale/Road.fmu")).unwrap();
    std::fs::copy(here.join("fmu/HalfCar.fmu"), here.join("stale/QuarterCar2DOF.fmu")).unwrap();
    let road = ["--road-class", "C", "--speed", "20"];
    let cases: [(&[&str], &str); 13] = [
        (&["describe", "--model", "road.toml"], "names the unit Road, which ridefmu ships as it is"),
        (&["frf", "--model", "noroad.toml"], "NoRoad has no roads, whose profiles frf excites by default"),
        (&[&["ride", "--model", "noroad.toml"][..], &road].concat(), "ride drives the car over a road, and NoRoad has no [[roads]]"),
        (&["harmonic", "--model", "noroad.toml", "--wavelength", "5", "--speed", "20"], "harmonic drives the car over a road"),
        (&["compare", "--model", "nobody.toml"], "compare ranks the laws by the body's acceleration body.a"),
        (
            &["package", "--model", "blowup.toml", "--out", "out", "--platform", "linux64"],
            "packaging evaluates the model with every parameter",
        ),
        (
            &[
                &["sweep", "QuarterCar2DOF", "--grid", "4294967296"][..],
                &road,
                &["--vary", "suspension.damping=100..200", "--vary", "suspension.stiffness=1e4..2e4"],
            ]
            .concat(),
            "more than 2^64 designs exceed one sweep's 10000000",
        ),
        (
            &[&["sweep", "QuarterCar2DOF", "--random", "20000000"][..], &road, &["--vary", "suspension.damping=100..200"]].concat(),
            "20000000 designs exceed one sweep's 10000000",
        ),
        (
            &["ride", "BicycleCar", "--road-class", "C", "--speed", "1e-305", "--white"],
            "a road vehicle's speed is between 1e-3 and 1e3 m/s",
        ),
        (
            &["simulate", "QuarterCar2DOF", "--fmu-dir", "fmu", "--road", "flat", "--duration", "1e100", "--step", "1e100"],
            "overflows double precision",
        ),
        (&["simulate", "QuarterCar2DOF", "--fmu-dir", "fmu", "--road", "file:high.csv", "--duration", "0.01"], "overflow double precision"),
        (
            &["simulate", "QuarterCar2DOF", "--fmu-dir", "fmu", "--road", "file:squares.csv", "--duration", "0.01"],
            "RMS or VDV overflows double precision",
        ),
        (&["simulate", "QuarterCar2DOF", "--fmu-dir", "stale", "--duration", "0.1"], "is not this ridefmu's QuarterCar2DOF"),
    ];
    for (args, message) in cases {
        let output = run(args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(stderr.contains(message) && !stderr.contains("panicked"), "{args:?}: {stderr}");
    }
    // Ends, with numbers or a refusal, within what a ride of a bicycle car takes many times over.
    let mut child = Command::new(env!("CARGO_BIN_EXE_ridefmu"))
        .args(["ride", "--model", "bigseat.toml", "--road-class", "C", "--speed", "20", "--white"])
        .current_dir(&here)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() {
        if start.elapsed().as_secs() > 60 {
            child.kill().unwrap();
            panic!("ride on a 1e305 point still runs after 60 s");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(matches!(child.wait().unwrap().code(), Some(0 | 1)));
    std::fs::remove_dir_all(&here).unwrap();
}
