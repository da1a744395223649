//! Model files: `name` defaults to the file stem, every error names the
//! file once, TOML syntax errors say line and column once, and no nesting
//! overflows the stack.

use beatlab::error::ModelError;
use beatlab::model::Model;
use beatlab::Error;
use std::io::Write;

const BODY: &str = "coordinates = [\"x\"]\n[[inertia]]\nvalue = 2\nvelocity = { x = 1 }\n\
                    [[spring]]\nvalue = 8\nstretch = { x = 1 }\n";

fn file(name: &str, text: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::File::create(&path)
        .unwrap()
        .write_all(text.as_bytes())
        .unwrap();
    (dir, path)
}

#[test]
fn name_defaults_to_the_file_stem() {
    let (_d, path) = file("foo.toml", BODY);
    assert_eq!(Model::from_path(&path).unwrap().name(), "foo");
    let (_d, path) = file("bar.model.toml", BODY);
    assert_eq!(Model::from_path(&path).unwrap().name(), "bar.model");
    let (_d, path) = file("named.toml", &format!("name = \"given\"\n{BODY}"));
    assert_eq!(Model::from_path(&path).unwrap().name(), "given");
}

#[test]
fn name_of_text_without_a_file_is_model() {
    assert_eq!(Model::from_toml(BODY).unwrap().name(), "model");
    assert_eq!(beatlab::model::DEFAULT_NAME, "model");
}

#[test]
fn errors_in_a_file_name_the_file_once() {
    let (_d, path) = file("x.toml", &format!("{BODY}colour = 1\n"));
    let e = Model::from_path(&path).unwrap_err();
    let shown = path.display().to_string();
    assert!(matches!(&e, Error::InFile { path, .. } if *path == shown));
    assert!(matches!(
        e.root(),
        Error::Model(ModelError::UnknownKey { .. })
    ));
    let r = e.report();
    assert!(
        r.starts_with(&format!("{shown}: unknown key `colour`")),
        "{r}"
    );
    assert_eq!(r.matches(&shown).count(), 1, "{r}");
    // A file that cannot be read is an Io error naming it, not wrapped again.
    let missing = path.with_file_name("missing.toml");
    let e = Model::from_path(&missing).unwrap_err();
    assert!(matches!(e, Error::Io { .. }));
    assert_eq!(
        e.report().matches("missing.toml").count(),
        1,
        "{}",
        e.report()
    );
}

#[test]
fn syntax_errors_give_line_and_column_once() {
    let text = format!("{BODY}[[spring]]\nvalue = = 3\n");
    let e = Model::from_toml(&text).unwrap_err();
    let r = e.report();
    assert!(
        r.starts_with("model is not valid TOML: line 9, column 9: "),
        "{r}"
    );
    assert_eq!(r.matches("line").count(), 1, "{r}");
    assert!(!r.contains('\n') && !r.contains('|'), "snippet in {r}");
    // Columns count characters, not bytes.
    let e = Model::from_toml("name = \"é\" x\n").unwrap_err();
    assert!(e.report().contains("line 1, column 12: "), "{}", e.report());
    // Through a file, the file comes first.
    let (_d, path) = file("bad.toml", "name = \n");
    let r = Model::from_path(&path).unwrap_err().report();
    assert!(
        r.starts_with(&format!(
            "{}: model is not valid TOML: line 1, column ",
            path.display()
        )),
        "{r}"
    );
}

#[test]
fn deep_toml_nesting_is_refused() {
    for text in [
        format!("x = {}{}", "[".repeat(100_000), "]".repeat(100_000)),
        format!("x = {}1{}", "{a=".repeat(100_000), "}".repeat(100_000)),
        "[".repeat(100_000),
    ] {
        let r = Model::from_toml(&text).unwrap_err().report();
        assert!(
            r.contains("line 1, column ") && r.contains("nested more than 64 levels deep"),
            "{r}"
        );
    }
    // Brackets in strings and comments do not count.
    let text = format!(
        "description = \"{0}\"\n# {0}\nname = '''{0}'''\n{BODY}",
        "[".repeat(1000)
    );
    Model::from_toml(&text).unwrap();
}

#[test]
fn deep_expressions_in_a_file_are_refused() {
    let n = 100_000;
    for value in [
        format!("{}1{}", "(".repeat(n), ")".repeat(n)),
        format!("{}1", "-".repeat(n)),
        vec!["2"; n].join("^"),
    ] {
        let text = BODY.replace("value = 2", &format!("value = \"{value}\""));
        let r = Model::from_toml(&text).unwrap_err().report();
        assert!(
            r.contains("[[inertia]] #1: value: cannot parse expression")
                && r.contains("nested more than 256 levels deep")
                && r.len() < 400,
            "{}",
            &r[..r.len().min(400)]
        );
    }
}

#[test]
fn too_many_coordinates_are_refused() {
    // Past the dense limit a model reads, but its dense assembly refuses
    // (without allocating the n × n matrices); past 10⁷ nothing is read.
    let n = beatlab::model::MAX_DENSE_DOF + 1;
    let names: Vec<String> = (0..n).map(|i| format!("\"x{i}\"")).collect();
    let text = format!(
        "coordinates = [{}]\n[[inertia]]\nvalue = 1\nvelocity = {{ x0 = 1 }}\n",
        names.join(",")
    );
    let model = Model::from_toml(&text).unwrap();
    let r = model.assemble().unwrap_err().report();
    assert!(
        r.contains(&format!("{n} degrees of freedom")) && r.contains("n ≤ 5000"),
        "{r}"
    );
    let r = Model::from_toml("coordinates = { count = 10000001 }")
        .unwrap_err()
        .report();
    assert!(
        r.contains("coordinates.count = 10000001") && r.contains("1 to 10000000"),
        "{r}"
    );
}

#[test]
fn generated_coordinates_are_the_prefix_and_the_decimal_index() {
    // Past 2¹⁵ the names are made in parallel: the same names in order.
    for (prefix, count) in [("q", 1), ("x_", 12), ("node", 40_000)] {
        let m = Model::with_generated_coordinates("m", prefix, count).unwrap();
        let want: Vec<String> = (1..=count).map(|i| format!("{prefix}{i}")).collect();
        assert_eq!(m.coordinates(), want.as_slice());
        assert!(m.coordinates().iter().all(|c| c.capacity() == c.len()));
    }
}

/// `angles` marks coordinates as angles (rad), the rest stay lengths; a
/// name that is not a coordinate is refused with the closest one, a name
/// listed twice too.
#[test]
fn angles_mark_coordinates_in_rad_and_unknown_names_are_refused() {
    use beatlab::model::CoordinateKind::{Angle, Length};
    let text = "coordinates = [\"x\", \"th\"]\nangles = [\"th\"]\n\
                [[inertia]]\nvalue = 2\nvelocity = { x = 1 }\n\
                [[inertia]]\nvalue = 0.5\nvelocity = { th = 1 }\n\
                [[spring]]\nvalue = 8\nstretch = { x = 1 }\n\
                [[spring]]\nvalue = 4.905\nstretch = { th = 1 }\n";
    let m = Model::from_toml(text).unwrap();
    assert_eq!(
        (m.coordinate_kind(0), m.coordinate_kind(1)),
        (Length, Angle)
    );
    assert_eq!(m.coordinate_kinds(), Some(vec![Length, Angle]));
    assert_eq!((Angle.unit(), Angle.velocity_unit()), ("rad", "rad/s"));
    let plain = Model::from_toml(BODY).unwrap();
    assert_eq!(
        (plain.coordinate_kind(0), plain.coordinate_kinds()),
        (Length, None)
    );
    let e = Model::from_toml(&text.replace("angles = [\"th\"]", "angles = [\"tha\"]"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("angles") && e.contains("tha") && e.contains("th"),
        "{e}"
    );
    let e = Model::from_toml(&text.replace("angles = [\"th\"]", "angles = [\"th\", \"th\"]"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("`th`") && e.contains("twice"), "{e}");
    let e = Model::from_toml(&text.replace("angles = [\"th\"]", "angles = \"th\""))
        .unwrap_err()
        .to_string();
    assert!(e.contains("angles"), "{e}");
}
