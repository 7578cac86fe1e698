//! Reading a link, as `docs/url-format.md` describes it: keys and values percent-decoded
//! like a query string, a seed and parameters, a chromosome with an optional start, and
//! every problem of a refused link reported in a sentence naming its parameter (the
//! sentences the document lists are pinned here word for word).

use predator_cga::formats::{run_link, Link, LinkProblem, Params, StartChoice};

const PAPER_FIGURE_4: &str = "1573146157314615731461573146157314615731461573146157314615731461";

fn problems(link: &str) -> Vec<String> {
    Link::parse(link)
        .expect_err("refused")
        .problems()
        .iter()
        .map(|p| p.to_string())
        .collect()
}

#[test]
fn a_run_link_sets_up_its_seed_and_parameters() {
    let link = Link::parse(
        "#seed=42&population=24&generations=40&starts_per_generation=4&fixed_positions=8",
    )
    .unwrap();
    assert!(link.names_run() && !link.is_empty());
    assert!(link.names("population") && !link.names("steps"));
    let p = link.params();
    assert_eq!(
        (p.seed, p.config.population, p.config.generations),
        (42, 24, 40)
    );
    assert_eq!(
        p.config.steps, 100,
        "unnamed parameters keep the paper's settings"
    );
    let l =
        Link::parse("#seed=7&fitness=literal&mutation_rate=1%2F100&predator_moves.0.forward=5.5")
            .unwrap();
    let c = &l.params().config;
    assert_eq!(c.mutation_rate, 1.0 / 100.0);
    assert_eq!(c.predator_moves[0].forward, 5.5);
    assert_eq!(c.fitness.name(), "literal");
}

#[test]
fn a_predator_link_opens_its_chromosome_from_its_start() {
    let l = Link::parse(&format!("#c={PAPER_FIGURE_4}")).unwrap();
    assert_eq!(l.chromosome().unwrap().to_string(), PAPER_FIGURE_4);
    assert_eq!(l.start(), None);
    assert!(!l.names_run() && !l.is_empty());
    // The paper's spaced form, as + or %20.
    let spaced: Vec<String> = PAPER_FIGURE_4.chars().map(String::from).collect();
    for sep in ["+", "%20"] {
        let l = Link::parse(&format!("#c={}&start=12", spaced.join(sep))).unwrap();
        assert_eq!(l.chromosome().unwrap().to_string(), PAPER_FIGURE_4);
        assert_eq!(l.start(), Some(StartChoice::Fixed(12)));
    }
    let l = Link::parse(&format!(
        "c={PAPER_FIGURE_4}&start=random&seed=3&population=64"
    ))
    .unwrap();
    assert_eq!(l.start(), Some(StartChoice::Random));
    assert_eq!(l.params().seed, 3);
}

#[test]
fn empty_links_versions_and_whole_addresses() {
    assert!(Link::parse("").unwrap().is_empty());
    assert!(Link::parse("#").unwrap().is_empty());
    assert!(Link::parse("#v=1").unwrap().is_empty());
    let l = Link::parse("http://127.0.0.1:8080/index.html?x=1#seed=5").unwrap();
    assert_eq!(l.params().seed, 5);
    assert_eq!(
        problems("#v=2"),
        ["link version '2' is not known (this page reads version 1)"]
    );
}

#[test]
fn every_problem_is_named_as_the_document_says() {
    for (link, says) in [
        ("#population=0", "parameter population: 0 is out of range (allowed 2 to 10000)"),
        (
            "#seed=abc",
            "parameter seed: 'abc' is not a whole number from 0 to 18446744073709551615",
        ),
        (
            "#c=1573x",
            "parameter 'c' (the chromosome): character 5 is 'x', but a chromosome holds only the octal digits 0-7",
        ),
        ("#seed=1&seed=2", "parameter 'seed' appears twice"),
        (
            "#c=0000000000000000000000000000000000000000000000000000000000000000&start=12&fixed_positions=8",
            "parameter 'start': 12 is past the last of the 8 fixed start positions",
        ),
        ("#population", "'population' has no value (expected name=value)"),
        ("#start=3", "parameter 'start' needs a chromosome ('c') to replay"),
        (
            "#vs=0000000000000000000000000000000000000000000000000000000000000000",
            "parameter 'vs' needs a chromosome ('c') to compare it with",
        ),
        (
            "#c=0000000000000000000000000000000000000000000000000000000000000000&start=0",
            "parameter 'start': '0' is not a start position (1, 2, … or random)",
        ),
        (
            "#mutation_rate=1/x",
            "parameter mutation_rate: '1/x' is not a number or a fraction like 1/300",
        ),
        ("#population=%FF", "'%FF' is not valid text once decoded"),
        (
            "#workers=0",
            "parameter 'workers': '0' is not a number of workers (1 to 16)",
        ),
        (
            "#workers=17",
            "parameter 'workers': '17' is not a number of workers (1 to 16)",
        ),
        (
            "#workers=two",
            "parameter 'workers': 'two' is not a number of workers (1 to 16)",
        ),
        (
            "#workers=",
            "parameter 'workers': '' is not a number of workers (1 to 16)",
        ),
    ] {
        assert_eq!(problems(link), [says], "{link}");
    }
    let colour = problems("#colour=red");
    assert!(
        colour[0].starts_with("'colour' is not a parameter of this page (known: c, start, seed")
    );
    let c = problems("#c=123");
    assert!(
        c[0].contains("64 octal digits") && c[0].contains("has 3"),
        "{c:?}"
    );
    let c = problems("#c=");
    assert!(c[0].contains("the chromosome"), "{c:?}");
}

#[test]
fn all_problems_are_listed_and_long_values_are_shortened() {
    let all = problems("#seed=abc&population=0&colour=red&c=1");
    assert_eq!(all.len(), 4, "{all:?}");
    assert!(
        all[0].contains("seed") && all[3].contains("population"),
        "{all:?}"
    );
    let long = format!("#{}=1", "x".repeat(500));
    let e = problems(&long);
    assert!(
        e[0].chars().count() < 280 && e[0].contains("… (420 more of 500 characters)"),
        "{e:?}"
    );
    let flood = format!("#population={}", "9".repeat(5000));
    assert!(problems(&flood)[0].len() < 300);
    let huge = format!("#seed={}", "1".repeat(8001));
    let e = Link::parse(&huge).unwrap_err();
    assert!(
        matches!(e.problems(), [LinkProblem::TooLong { len: 8006 }]),
        "{e}"
    );
}

#[test]
fn values_are_percent_encoded_so_any_text_reads_back() {
    // Only the unreserved characters stand for themselves; the rest are escaped.
    let mut p = Params::paper();
    p.set("fitness", "literal").unwrap();
    p.set("predator_moves.0.turn", "-1e-7").unwrap();
    let link = run_link(&p);
    assert_eq!(link, "#seed=1&fitness=literal&predator_moves.0.turn=-1e-7");
    assert_eq!(Link::parse(&link).unwrap().params(), &p);
    let l = Link::parse("#fitness=%6Citeral&population=%32%34").unwrap();
    assert_eq!(l.params().config.population, 24);
}

#[test]
fn the_worker_count_is_a_page_setting_not_a_run_parameter() {
    let link = Link::parse("#seed=42&workers=4").expect("parses");
    assert_eq!(link.workers(), Some(4));
    assert!(!run_link(link.params()).contains("workers"));
    let only = Link::parse("#workers=16").expect("parses");
    assert!(!only.names_run() && !only.is_empty());
    assert_eq!(only.params(), &Params::default());
    assert_eq!(Link::parse("").expect("empty").workers(), None);
}

#[test]
fn present_asks_for_presentation_mode_and_names_nothing_else() {
    let link = Link::parse(
        "#c=0000000000000000000000000000000000000000000000000000000000000000&start=5&present",
    )
    .expect("parses");
    assert!(link.present());
    assert_eq!(link.start(), Some(StartChoice::Fixed(5)));
    let only = Link::parse("#present").expect("parses");
    assert!(only.present() && !only.names_run());
    assert!(!Link::parse("#seed=3").expect("parses").present());
}

/// A fragment that is not `name=value` pairs at all is no link: the page's own
/// anchors (its "Skip to the experiment" link is `#main`) open the page normally
/// instead of listing a problem. A lone parameter name is still a link without its
/// value, and so refused.
#[test]
fn an_anchor_is_not_a_link() {
    for anchor in [
        "#main",
        "main",
        "#top",
        "#figure-5",
        "http://127.0.0.1:8080/#main",
    ] {
        let l = Link::parse(anchor).unwrap_or_else(|e| panic!("{anchor}: {e}"));
        assert!(l.is_empty(), "{anchor}");
    }
    assert_eq!(
        problems("#population"),
        ["'population' has no value (expected name=value)"]
    );
    assert_eq!(problems("#c"), ["'c' has no value (expected name=value)"]);
    assert_eq!(
        problems("#main&seed=2"),
        ["'main' has no value (expected name=value)"]
    );
}

/// At most ten problems are listed, the rest counted: a link of 3,999 bad pieces gives
/// a message of a few hundred characters, not 160,000.
#[test]
fn problems_are_capped() {
    let e = Link::parse(&"x&".repeat(3_999)).unwrap_err();
    assert_eq!(e.problems().len(), 11);
    assert_eq!(e.count(), 3_999);
    assert_eq!(e.problems()[10], LinkProblem::More { count: 3_989 }, "{e}");
    assert!(e.to_string().len() < 1_000, "{e}");
}

#[test]
fn embed_asks_for_the_frame_view_and_names_nothing_else() {
    let link = Link::parse(
        "#c=0000000000000000000000000000000000000000000000000000000000000000&embed&start=2",
    )
    .expect("parses");
    assert!(link.embed() && !link.present());
    assert_eq!(link.start(), Some(StartChoice::Fixed(2)));
    let only = Link::parse("#embed").expect("parses");
    assert!(only.embed() && !only.names_run());
    let run = Link::parse("#seed=3&embed").expect("parses");
    assert!(run.embed() && run.names_run());
    assert!(!Link::parse("#seed=3").expect("parses").embed());
    assert!(
        Link::parse("#seed=3&embed=1").is_err(),
        "embed takes no value"
    );
}

#[test]
fn the_page_reads_a_link_as_one_view() {
    use predator_cga::formats::LinkView;
    let prey = "2".repeat(64);
    let link = format!(
        "#mode=coevolve&seed=3&c={PAPER_FIGURE_4}&prey={prey}&start=7&generation=4&trial=1&workers=2&present"
    );
    let view = Link::parse(&link).unwrap().view();
    assert_eq!(
        view,
        LinkView {
            names_run: true,
            mode: Some("coevolve"),
            against: None,
            predator: Some(PAPER_FIGURE_4.into()),
            versus: None,
            prey: Some(prey),
            start: Some(7),
            random_start: false,
            origin: Some("the best predator of generation 4, trial 1".into()),
            workers: Some(2),
            present: true,
        }
    );
    let against = format!(
        "#mode=prey&against={PAPER_FIGURE_4}&c={PAPER_FIGURE_4}&vs={}&start=random",
        "1".repeat(64)
    );
    let view = Link::parse(&against).unwrap().view();
    assert_eq!(view.mode, Some("prey"));
    assert_eq!(view.against.as_deref(), Some(PAPER_FIGURE_4));
    assert_eq!(view.versus, Some("1".repeat(64)));
    assert!(view.random_start && view.start.is_none());
    assert_eq!(Link::parse("").unwrap().view(), LinkView::default());
}
