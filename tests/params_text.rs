//! Parameters as text, the page's parameters form and the CLI's `--set` alike: a value
//! is set only when it reads and the whole configuration stays valid; a refused one
//! changes nothing and says why, naming the field. The mutation rate reads and shows as
//! a fraction (`1/300`); the movement tables round-trip through their JSON.

use predator_cga::formats::{Params, ParamsError};

#[test]
fn bad_parameters_are_refused_and_change_nothing() {
    let mut p = Params::paper();
    let before = p.clone();
    let e = p.set("population", "0").unwrap_err();
    assert_eq!(e.field(), "population");
    assert_eq!(
        e.to_string(),
        "population: 0 is out of range (allowed 2 to 10000)"
    );
    let e = p.set("mutation_rate", "lots").unwrap_err();
    assert_eq!(e.to_string(), "mutation_rate: 'lots' is not a number");
    let e = p.set("population", "12.5").unwrap_err();
    assert!(e.to_string().contains("whole number"), "{e}");
    assert!(e.to_string().contains("(allowed 2 to 10000)"), "{e}");
    // A negative count is out of the same range as 0, with the same words.
    let e = p.set("population", "-4").unwrap_err();
    assert_eq!(
        e.to_string(),
        "population: '-4' is out of range (allowed 2 to 10000)"
    );
    let e = p.set("elitism", "-1").unwrap_err();
    assert!(
        e.to_string()
            .ends_with("is out of range (allowed 0 to 255)"),
        "{e}"
    );
    assert!(matches!(
        p.set("no_such_thing", "1"),
        Err(ParamsError::Unknown { .. })
    ));
    assert!(matches!(p.set("seed", "-1"), Err(ParamsError::Seed { .. })));
    let e = p.set("fitness", "fastest").unwrap_err();
    assert_eq!(e.field(), "fitness");
    // Set alone, a value out of range with its sibling is refused (the form's rule)...
    let e = p.set("obstacle_medium", "20").unwrap_err();
    assert!(e.to_string().contains("allowed 25 to 150"), "{e}");
    assert_eq!(p, before);
    // ...while assigned together and validated once, the pair is fine (links, --set).
    p.assign("obstacle_medium", "20").unwrap();
    p.assign("obstacle_near", "10").unwrap();
    p.validate().unwrap();
}

#[test]
fn the_mutation_rate_reads_and_shows_as_a_fraction() {
    let mut p = Params::paper();
    assert_eq!(p.get("mutation_rate").unwrap(), "1/300");
    p.set("mutation_rate", "1/150").unwrap();
    assert_eq!(p.get("mutation_rate").unwrap(), "1/150");
    p.set("mutation_rate", " 2 / 8 ").unwrap();
    assert_eq!(p.config.mutation_rate, 0.25);
    p.set("mutation_rate", "0.3").unwrap();
    assert_eq!(p.get("mutation_rate").unwrap(), "0.3");
    assert_eq!(p.get("seed").unwrap(), "1");
    assert_eq!(p.get("fitness").unwrap(), "paper");
    assert_eq!(p.get("population").unwrap(), "256");
    assert!(p.get("popsize").is_err());
}

#[test]
fn the_changed_fields_are_those_a_link_names() {
    let mut p = Params::paper();
    p.set("population", "24").unwrap();
    p.set("fitness", "literal").unwrap();
    p.set("prey_moves.7.turn", "40").unwrap();
    assert_eq!(
        p.changed_fields(),
        [
            ("fitness".to_string(), "literal".to_string()),
            ("population".to_string(), "24".to_string()),
            ("prey_moves.7.turn".to_string(), "40".to_string()),
        ]
    );
    assert!(p.summary().starts_with("population 24 · 300 generations"));
}

#[test]
fn movement_tables_round_trip_and_are_validated() {
    let mut p = Params::paper();
    let tables = p.movement_tables();
    p.set_movement_tables(&tables).unwrap();
    assert_eq!(p, Params::paper());
    let e = p
        .set_movement_tables("{\"predator_moves\": []}")
        .unwrap_err();
    assert!(
        e.to_string().starts_with("movement tables: not valid"),
        "{e}"
    );
    let wild = tables.replacen("6.0", "99.0", 1);
    let e = p.set_movement_tables(&wild).unwrap_err();
    assert!(e.to_string().contains("predator_moves.0.forward"), "{e}");
    assert_eq!(p, Params::paper());
}
