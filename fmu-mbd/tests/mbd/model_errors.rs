//! Malformed model files: every mistake is an error naming the entry and the field.

use fmu_mbd::{Model, System};

const BODY: &str = "[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [0.1, 0.1, 0.1]\n";

fn err(text: &str) -> String {
    Model::from_toml_str(text).unwrap_err().to_string()
}

fn has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} lacks {p:?}");
    }
}

#[test]
fn errors_name_the_entry_and_field() {
    has(&err("[[body]]\nname = \"arm\"\nmass = -1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["body 'arm'", "mass"]);
    has(&err("[[body]]\nname = \"arm\"\nmass = 0.0\ninertia = [1.0, 1.0, 1.0]\n"), &["body 'arm'", "mass"]);
    has(
        &err("[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [1.0, 1.0, -1.0]\n"),
        &["body 'arm'", "inertia", "positive definite"],
    );
    has(
        &err("[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\nproducts = [2.0, 0.0, 0.0]\n"),
        &["body 'arm'", "inertia"],
    );
    has(&err("[[body]]\nname = \"arm\"\nmasss = 1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["body 'arm'", "masss"]);
    has(&err(&format!("{BODY}{BODY}")), &["body 'arm'", "already used"]);
    has(
        &err(&format!("{BODY}[[body.marker]]\nname = \"m\"\nz_axis = [0.0, 2.0, 0.0]\n")),
        &["body 'arm' marker 'm'", "z_axis", "unit"],
    );
    has(&err(&format!("{BODY}[[body.marker]]\nname = \"m\"\nquat = [0.5, 0.0, 0.0, 0.0]\n")), &["marker 'm'", "quat"]);
    has(&err(&format!("{BODY}[[marker]]\nname = \"m\"\nbody = \"lever\"\n")), &["marker 'm'", "body", "lever"]);
    has(
        &err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"revolute\"\ni = \"ground\"\nj = \"lever\"\n")),
        &["joint 'j'", "`j`", "no body named 'lever'"],
    );
    has(
        &err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"revolute\"\ni = \"ground.pin\"\nj = \"arm\"\n")),
        &["joint 'j'", "`i`", "no marker"],
    );
    has(
        &err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"hinge\"\ni = \"ground\"\nj = \"arm\"\n")),
        &["joint 'j'", "type", "hinge"],
    );
    has(&err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"fixed\"\ni = \"ground\"\nj = \"arm\"\ndriver = {{ speed = 1.0 }}\n")), &["joint 'j'", "driver"]);
    has(&err(&format!("{BODY}[[joint]]\nname = \"j\"\ntype = \"prismatic\"\ni = \"ground\"\nj = \"arm\"\ndriver = {{ speed = 1.0, ramp = [1.0, 0.5] }}\n")), &["joint 'j' driver", "ramp"]);
    has(
        &err(&format!("{BODY}[[spring_damper]]\nname = \"s\"\ni = \"ground\"\nj = \"arm\"\nstiffness = -5.0\n")),
        &["spring_damper 's'", "stiffness"],
    );
    has(
        &err(&format!("{BODY}[[spring_damper]]\nname = \"arm\"\ni = \"ground\"\nj = \"arm\"\nstiffness = 5.0\n")),
        &["spring_damper 'arm'", "already used by body 'arm'"],
    );
    has(&err(&format!("{BODY}[[force]]\nname = \"f\"\nat = \"ground\"\n")), &["force 'f'", "at"]);
    has(&err(&format!("{BODY}coupled = [\"roller\"]\n")), &["body 'arm'", "coupled"]);
    has(&err(&format!("coupled = [\"roller\"]\n{BODY}")), &["coupled", "roller"]);
    has(&err("[[body]]\nname = \"ground\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["reserved"]);
    has(&err("[[body]]\nname = \"a.b\"\nmass = 1.0\ninertia = [1.0, 1.0, 1.0]\n"), &["name", "a.b"]);
    has(&err("bodies = []\n"), &["bodies"]);
    has(&err("[solver]\nrho_inf = 2.0\n"), &["[solver]", "rho_inf"]);
}

#[test]
fn file_errors_name_the_file() {
    let dir = std::env::temp_dir().join(format!("fmu-mbd-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, "[[body]]\nname = \"arm\"\nmass = -1.0\ninertia = [1.0, 1.0, 1.0]\n").unwrap();
    let e = Model::from_file(&path).unwrap_err().to_string();
    has(&e, &["bad.toml", "body 'arm'", "mass"]);
    let e = Model::from_file(dir.join("missing.toml")).unwrap_err().to_string();
    has(&e, &["missing.toml"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn not_assemblable_names_the_joint() {
    // Two revolutes on parallel axes 1 m apart cannot both hold a body whose pins are 0.5 m apart.
    let text = r#"
[[body]]
name = "link"
mass = 1.0
inertia = [0.1, 0.1, 0.1]
  [[body.marker]]
  name = "a"
  position = [-0.25, 0.0, 0.0]
  [[body.marker]]
  name = "b"
  position = [0.25, 0.0, 0.0]
[[marker]]
name = "p"
body = "ground"
position = [-0.5, 0.0, 0.0]
[[marker]]
name = "q"
body = "ground"
position = [0.5, 0.0, 0.0]
[[joint]]
name = "left"
type = "revolute"
i = "ground.p"
j = "link.a"
[[joint]]
name = "right"
type = "revolute"
i = "ground.q"
j = "link.b"
"#;
    let e = System::new(Model::from_toml_str(text).unwrap()).unwrap_err().to_string();
    has(&e, &["assembly", "joint '"]);
}

#[test]
fn params_list_and_override() {
    let mut m = Model::from_toml_str(crate::press_roller::PRESS_ROLLER).unwrap();
    let names: Vec<String> = m.param_names().into_iter().map(|p| p.name).collect();
    for n in [
        "carriage.mass",
        "travel.speed",
        "downforce.stiffness",
        "downforce.damping",
        "downforce.free_length",
        "downforce.preload",
        "mbd.dt_max",
        "mbd.rho_inf",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} missing from {names:?}");
    }
    let info = m.param_names().into_iter().find(|p| p.name == "travel.speed").unwrap();
    assert_eq!((info.unit, info.value), (Some("m/s"), 2.0));
    m.set_param("downforce.stiffness", 4000.0).unwrap();
    assert_eq!(m.springs[0].stiffness, 4000.0);
    assert!(m.set_param("carriage.mass", 0.0).unwrap_err().to_string().contains("carriage.mass"));
    assert!(m.set_param("downforce.stiffness", -1.0).is_err());
    assert!(m.set_param("mbd.rho_inf", 1.5).is_err());
    assert!(m.set_param("nothing.here", 1.0).unwrap_err().to_string().contains("nothing.here"));
}

#[test]
fn wrong_types_name_the_field() {
    let e = err("[[body]]\nname = \"arm\"\nmass = \"heavy\"\ninertia = [1.0, 1.0, 1.0]\n");
    eprintln!("{e}");
    has(&e, &["body 'arm'", "mass"]);
    let e = err("[[body]]\nname = \"arm\"\nmass = 1.0\n");
    eprintln!("{e}");
    has(&e, &["body 'arm'", "inertia"]);
    let e = err("[[body]]\nname = \"arm\"\nmass = 1.0\ninertia = [1.0, 1.0]\n");
    eprintln!("{e}");
    has(&e, &["body 'arm'", "inertia"]);
}

#[test]
fn new_entries_name_the_entry_and_field() {
    let two = "[[body]]\nname = \"a\"\nmass = 1.0\ninertia = [0.1, 0.1, 0.1]\n[[body]]\nname = \"b\"\nmass = 1.0\ninertia = [0.1, 0.1, 0.1]\n[[joint]]\nname = \"ja\"\ntype = \"revolute\"\ni = \"ground\"\nj = \"a\"\n[[joint]]\nname = \"jb\"\ntype = \"prismatic\"\ni = \"ground\"\nj = \"b\"\n";
    let coupler = |body: &str| format!("{two}[[coupler]]\nname = \"c\"\n{body}\n");
    has(
        &err(&coupler("type = \"worm\"\ninput = \"ja\"\noutput = \"jb\"\nratio = 1.0")),
        &["coupler 'c'", "type", "worm"],
    );
    has(
        &err(&coupler("type = \"gear\"\ninput = \"ja\"\noutput = \"jb\"\nratio = 1.0")),
        &["coupler 'c'", "`output`", "prismatic", "revolute"],
    );
    has(
        &err(&coupler("type = \"rack_pinion\"\ninput = \"ja\"\noutput = \"jx\"\npitch_radius = 0.1")),
        &["coupler 'c'", "`output`", "no joint named 'jx'"],
    );
    has(
        &err(&coupler("type = \"rack_pinion\"\ninput = \"ja\"\noutput = \"jb\"\npitch_radius = 0.1\nratio = 0.1")),
        &["coupler 'c'", "ratio", "not both"],
    );
    has(
        &err(&coupler("type = \"rack_pinion\"\ninput = \"ja\"\noutput = \"jb\"\npitch_radius = -0.1")),
        &["coupler 'c'", "pitch_radius"],
    );
    has(
        &err(&coupler("type = \"ratio\"\ninput = \"ja\"\noutput = \"jb\"\nratio = 2.0\nefficiency = 1.5")),
        &["coupler 'c'", "efficiency"],
    );
    has(
        &err(&coupler("type = \"ratio\"\ninput = \"ja\"\noutput = \"jb\"\nratio = 2.0\nmesh = \"internal\"")),
        &["coupler 'c'", "mesh", "gear"],
    );
    has(
        &err(&coupler("type = \"noncircular\"\ninput = \"ja\"\noutput = \"ja\"\ntable = [[0.0, 0.0], [1.0, 1.0]]")),
        &["coupler 'c'", "output"],
    );
    let nc = format!("{two}[[joint]]\nname = \"jc\"\ntype = \"revolute\"\ni = \"a\"\nj = \"b\"\n[[coupler]]\nname = \"c\"\ntype = \"noncircular\"\ninput = \"ja\"\noutput = \"jc\"\n");
    has(&err(&format!("{nc}table = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]\n")), &["coupler 'c'", "table", "4 points"]);
    has(
        &err(&format!("{nc}table = [[0.0, 0.0], [2.0, 1.0], [1.0, 2.0], [3.0, 3.0]]\n")),
        &["coupler 'c'", "table", "increase"],
    );
    has(
        &err(&format!("{two}[[torsion_spring]]\nname = \"t\"\njoint = \"jb\"\nstiffness = 1.0\n")),
        &["torsion_spring 't'", "joint", "prismatic"],
    );
    has(
        &err(&format!("{two}[[torsion_spring]]\nname = \"t\"\njoint = \"ja\"\nstiffness = -1.0\n")),
        &["torsion_spring 't'", "stiffness"],
    );
    has(
        &err(&format!("{two}[[bushing]]\nname = \"m\"\ni = \"ground\"\nj = \"a\"\nstiffness = [1.0, -1.0, 1.0]\n")),
        &["bushing 'm'", "stiffness"],
    );
    has(&err(&format!("{two}[[bushing]]\nname = \"m\"\ni = \"a\"\nj = \"a\"\n")), &["bushing 'm'", "same body"]);
    let drv = |d: &str| {
        format!("[[body]]\nname = \"a\"\nmass = 1.0\ninertia = [0.1, 0.1, 0.1]\n[[joint]]\nname = \"j\"\ntype = \"revolute\"\ni = \"ground\"\nj = \"a\"\ndriver = {{ {d} }}\n")
    };
    has(&err(&drv("type = \"sine\", of = \"position\", value = 1.0")), &["joint 'j' driver", "type", "sine"]);
    has(&err(&drv("type = \"ramp\", of = \"position\", value = [0.0, 1.0]")), &["joint 'j' driver", "`t`", "missing"]);
    has(
        &err(&drv("type = \"ramp\", of = \"speed\", t = [0.0, 1.0], value = [0.0, 1.0]")),
        &["joint 'j' driver", "`of`"],
    );
    has(
        &err(&drv("type = \"step\", of = \"position\", t = [1.0, 0.0], value = [0.0, 1.0]")),
        &["joint 'j' driver", "`t`"],
    );
    has(
        &err(&drv("type = \"constant\", of = \"position\", value = 1.0, initial = 0.0")),
        &["joint 'j' driver", "initial"],
    );
    has(
        &err(&drv("type = \"table\", of = \"velocity\", points = [[0.0, 1.0], [0.0, 2.0]]")),
        &["joint 'j' driver", "points", "increase"],
    );
    has(
        &err(&drv("type = \"table\", of = \"velocity\", points = [[0.0, 1.0], [1.0, 2.0]], interpolation = \"akima\"")),
        &["joint 'j' driver", "interpolation", "akima"],
    );
    let spring = |s: &str| {
        format!("[[body]]\nname = \"a\"\nmass = 1.0\ninertia = [0.1, 0.1, 0.1]\n[[spring_damper]]\nname = \"s\"\ni = \"ground\"\nj = \"a\"\nfree_length = 1.0\n{s}\n")
    };
    has(&err(&spring("")), &["spring_damper 's'", "stiffness", "missing"]);
    has(
        &err(&spring("stiffness = 1.0\nforce_table = [[0.0, 0.0], [1.0, 1.0]]")),
        &["spring_damper 's'", "force_table", "not both"],
    );
    has(&err(&spring("force_table = [[0.0, 0.0], [0.0, 1.0]]")), &["spring_damper 's'", "force_table", "increase"]);
    has(&err(&spring("stiffness = 1.0\ninterpolation = \"cubic\"")), &["spring_damper 's'", "interpolation"]);
    // The new joint kinds parse.
    for kind in ["universal", "planar", "inplane", "inline"] {
        Model::from_toml_str(&format!("[[body]]\nname = \"a\"\nmass = 1.0\ninertia = [0.1, 0.1, 0.1]\n[[joint]]\nname = \"j\"\ntype = \"{kind}\"\ni = \"ground\"\nj = \"a\"\n")).unwrap();
    }
}
