//! A link names its parameters in alphabetical order, so related ones can come in the
//! "wrong" order: `obstacle_medium` (which must be at least `obstacle_near`) before
//! `obstacle_near`. A link is read by assigning every key first and validating the whole
//! configuration once, so the page's own Share link of such a configuration opens, in
//! either order, and a link that really is out of range is still refused by name.

use predator_cga::formats::{run_link, Link, LinkProblem, Params};

fn params(pairs: &[(&str, &str)]) -> Params {
    let mut p = Params::paper();
    for (k, v) in pairs {
        p.assign(k, v).expect("a value of the right type");
    }
    p.validate().expect("a valid configuration");
    p
}

#[test]
fn the_share_link_of_lowered_obstacle_thresholds_opens() {
    let p = params(&[
        ("obstacle_near", "10"),
        ("obstacle_medium", "20"),
        ("seed", "4"),
    ]);
    let link = run_link(&p);
    assert_eq!(link, "#seed=4&obstacle_medium=20&obstacle_near=10");
    let back = Link::parse(&link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
    assert_eq!(back.params(), &p);
}

#[test]
fn related_parameters_may_come_in_any_order() {
    for link in [
        "#obstacle_near=10&obstacle_medium=20",
        "#obstacle_medium=20&obstacle_near=10",
        "#obstacle_medium=140&obstacle_near=130",
        "#elitism=30&population=31",
        "#population=31&elitism=30",
        "#robot_radius=50&start_min_sep=200",
        "#start_min_sep=200&robot_radius=50",
    ] {
        let back = Link::parse(link).unwrap_or_else(|e| panic!("{link} is refused: {e}"));
        assert!(back.names_run(), "{link}");
    }
}

#[test]
fn a_configuration_out_of_range_as_a_whole_is_still_refused_by_name() {
    let e = Link::parse("#obstacle_near=30&obstacle_medium=20").unwrap_err();
    let [LinkProblem::Parameter(p)] = e.problems() else {
        panic!("one parameter problem, got {e}");
    };
    assert_eq!(p.field(), "obstacle_medium");
    assert_eq!(
        e.to_string(),
        "parameter obstacle_medium: 20 is out of range (allowed 30 to 150)"
    );
    let e = Link::parse("#population=8&elitism=8").unwrap_err();
    assert!(
        e.to_string()
            .contains("parameter elitism: 8 is out of range"),
        "{e}"
    );
}
