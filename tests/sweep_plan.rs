//! A sweep's plan (src/sweep/plan.rs): the issue's plan as written, the movement scale,
//! and bad plans refused in one line naming the field.
#![cfg(not(target_arch = "wasm32"))]

use predator_cga::sweep::plan::Plan;
use predator_cga::Config;

const ISSUE: &str = "command = \"experiment\"\nseeds = [1, 2, 3]\ntrials = 1\ngenerations = 10\n\
    [set]\npopulation = 24\nfixed_positions = 10\n[vary]\nprey_hazard = [30, 40]\n";

#[test]
fn the_issues_plan_reads_as_six_runs() {
    let plan = Plan::parse(ISSUE, false).unwrap();
    assert_eq!(plan.run_count(), 6);
    let labels: Vec<String> = (0..6).map(|i| plan.run(i).unwrap().label()).collect();
    assert_eq!(labels[0], "prey_hazard=30 seed=1");
    assert_eq!(labels[4], "prey_hazard=40 seed=2");
    assert!(plan.run(6).is_none());
    let p = plan.params(1, 2).unwrap();
    assert_eq!(
        (p.config.population, p.config.prey_hazard, p.seed),
        (24, 40.0, 2)
    );
    assert_eq!(
        plan.arguments(&plan.run(3).unwrap()).unwrap().join(" "),
        "experiment --seed 1 --trials 1 --generations 10 --set fixed_positions=10 \
         --set population=24 --set prey_hazard=40"
    );
}

#[test]
fn the_move_scale_scales_forward_and_sideways() {
    let plan = Plan::parse(
        "command = \"experiment\"\nseeds = [1]\n[vary]\npredator_move_scale = [0.5, 1]\n",
        false,
    )
    .unwrap();
    let p = plan.params(0, 1).unwrap();
    assert_eq!(p.config.predator_moves[0].forward, 3.0);
    assert_eq!(p.config.predator_moves[2].left, -0.6);
    assert_eq!(p.config.predator_moves[2].turn, -35.0);
    let paper = Config {
        trials: 1,
        ..Config::paper()
    };
    assert_eq!(plan.params(1, 1).unwrap().config, paper);
}

#[test]
fn bad_plans_name_the_field() {
    let bad = |text: &str| Plan::parse(text, false).unwrap_err();
    let head = "command = \"experiment\"\nseeds = [1]\n";
    assert!(bad(&format!("{head}[vary]\nprey_hazrd = [1]")).starts_with(
        "vary.prey_hazrd: there is no parameter 'prey_hazrd'; did you mean 'prey_hazard'?"
    ));
    assert_eq!(
        bad(&format!("{head}[vary]\nprey_hazard = []")),
        "vary.prey_hazard: an empty list"
    );
    assert_eq!(
        bad(&format!("{head}[vary]\nprey_hazard = [30, 200]")),
        "vary.prey_hazard = 200: prey_hazard: 200 is out of range (allowed 0 to 150)"
    );
    assert_eq!(
        bad("command = \"experiment\"\nseeds = []"),
        "seeds: an empty list"
    );
    assert!(bad("command = \"run\"\nseeds = [1]").starts_with("command: 'run' is not"));
    assert!(bad(&format!("{head}colour = 3")).starts_with("colour: not a field of a plan"));
    assert!(bad(&format!("{head}trials = 0")).starts_with("trials: 0 is out of range"));
    assert!(bad(&format!("{head}[vary]\npredator_move_scale = [20]"))
        .starts_with("vary.predator_move_scale: 20 is out of range"));
    assert!(bad(&format!("{head}[set]\nseed = 3")).starts_with("set.seed:"));
    assert!(bad("command = \"experiment\"\nseeds = [1,\n").starts_with("line 2"));
    let list = |r: std::ops::Range<u32>| r.map(|i| i.to_string()).collect::<Vec<_>>().join(",");
    let big = format!(
        "command = \"experiment\"\nseeds = [{}]\n[vary]\npopulation = [{}]",
        list(0..250),
        list(2..403)
    );
    assert!(
        bad(&big).contains("100250 runs") && bad(&big).contains("--force"),
        "{}",
        bad(&big)
    );
    assert_eq!(Plan::parse(&big, true).unwrap().run_count(), 100_250);
}
