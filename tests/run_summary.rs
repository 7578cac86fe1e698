//! The run as a whole (`predator_cga::summary`): the whole-experiment work count agrees
//! with the evaluation the trials really run (the generations with a fixed evaluation,
//! every `fixed_interval`th and the last, and how many episodes each takes), and a
//! finished run's summary quotes its own records.

use predator_cga::cga::trial::Progress;
use predator_cga::summary::{
    episodes_before, generation_episodes, summarize, trial_episodes, Work,
};
use predator_cga::Experiment;

mod common;
use common::{small, small_every_2};

#[test]
fn the_work_count_follows_the_episodes_the_run_evaluates() {
    let config = small_every_2();
    let mut exp = Experiment::new(config.clone(), 9).unwrap();
    let mut episodes = 0u64;
    while !exp.is_done() {
        let Progress { episodes: e, .. } = exp.advance(7);
        episodes += e;
        let w = Work::of(&exp);
        assert_eq!(
            w.done, episodes as f64,
            "the work done is the episodes evaluated so far"
        );
    }
    let w = Work::of(&exp);
    assert_eq!(w.done, w.total);
    // Every 2nd generation and the last: the trials evaluated on the fixed positions at
    // generations 0, 2, 4 and 5, and the work count counted exactly those.
    for t in exp.finished() {
        let fixed: Vec<u32> = t
            .history
            .iter()
            .filter(|r| r.fixed.is_some())
            .map(|r| r.generation)
            .collect();
        assert_eq!(fixed, [0, 2, 4, 5], "trial {}", t.trial);
    }
    let fixed_episodes = generation_episodes(&config, 2) - generation_episodes(&config, 1);
    assert_eq!(
        fixed_episodes,
        16 * 5,
        "a fixed evaluation adds 16 × 5 episodes"
    );
    let per_trial: u64 = (0..=config.generations)
        .map(|g| generation_episodes(&config, g))
        .sum();
    assert_eq!(w.total, (per_trial * u64::from(config.trials)) as f64);
}

/// The work of a trial evolved elsewhere (the page's progress bar counts it before the
/// run takes the trial in) is the episodes a trial has run at that generation, as the
/// run counts its own trial in progress.
#[test]
fn the_work_of_a_trial_elsewhere_is_what_the_run_counts_for_its_own() {
    let config = small();
    let mut exp = Experiment::new(config.clone(), 3).unwrap();
    assert_eq!(episodes_before(&config, 0), 0);
    assert_eq!(
        episodes_before(&config, config.generations + 1),
        trial_episodes(&config)
    );
    assert_eq!(
        episodes_before(&config, config.generations + 9),
        trial_episodes(&config),
        "past the last generation it is the whole trial"
    );
    // At the start of each generation of the first trial, the run's own count.
    while exp.finished().is_empty() {
        let g = exp.current().unwrap().generation();
        if exp.current().unwrap().generation_progress() == 0.0 {
            assert_eq!(Work::of(&exp).done, episodes_before(&config, g) as f64);
        }
        exp.step_generation();
    }
    let sum: u64 = (0..=config.generations)
        .map(|g| generation_episodes(&config, g))
        .sum();
    assert_eq!(trial_episodes(&config), sum);
}

#[test]
fn a_summary_quotes_the_records_and_finds_the_best_predator() {
    let config = small();
    let mut exp = Experiment::new(config.clone(), 9).unwrap();
    while !exp.is_done() {
        exp.step_generation();
    }
    let histories: Vec<_> = exp
        .finished()
        .iter()
        .map(|t| t.history.as_slice())
        .collect();
    let all: Vec<u32> = (0..config.trials).collect();
    let s = summarize(&config, 9, &histories, &all, true);
    let g0: f64 = histories
        .iter()
        .map(|h| h[0].fixed.unwrap().mean)
        .sum::<f64>()
        / histories.len() as f64;
    assert_eq!(
        s.start.map(|m| m.mean),
        Some(g0),
        "generation 0 is the mean over trials of the fixed means"
    );
    assert!(
        s.rise.is_none() && s.plateau.is_none(),
        "a short run has no generation 50 or 170"
    );
    let best = s.best.expect("a best predator");
    let record = &histories[best.trial as usize][best.generation as usize];
    assert_eq!(best.chromosome, record.best_chromosome.to_string());
    assert!(
        record.fixed.is_some(),
        "the best predator comes from a generation with a fixed evaluation"
    );
    let max_rate = histories
        .iter()
        .flat_map(|h| {
            h.iter()
                .filter_map(|r| r.fixed.map(|f| f.best_capture_rate))
        })
        .fold(0.0, f64::max);
    assert_eq!(s.best_capture_rate, Some(max_rate));
    assert!(
        summarize(&config, 9, &histories, &all, false)
            .best
            .is_none(),
        "the best is looked for only when asked"
    );
    let one = summarize(&config, 9, &histories, &[1], true);
    assert_eq!(one.trials, [1]);
    assert_eq!(
        one.start.map(|m| m.mean),
        histories[1][0].fixed.map(|f| f.mean)
    );
}
