//! The CIAO matrix of a co-evolution as it grows in the page (docs/model.md section 11,
//! "Measuring an arms race"): each time both populations have a new champion with a
//! fixed evaluation (every 10th generation at the paper's settings), the matrix gains a
//! row (the new predator champion against every prey champion so far) and a column
//! (every predator champion so far against the new prey champion). Cells are computed
//! one at a time within a time budget per frame ([`CiaoGrid::advance`]), on the
//! trial's fixed positions, as [`Ciao::of_records`] computes the whole matrix for the
//! CLI, with the same cell values. It is drawn by [`crate::ciao_chart`], the drawing
//! the CLI's `ciao.svg` uses, on a canvas.

use super::plot::canvas_area;
use super::{js_error, now_ms, Policy, Run};
use crate::cga::chromosome::Chromosome;
use crate::cga::ciao::Ciao;
use crate::cga::coevolution::Setup;
use crate::cga::evaluation::{Evaluation, Evaluator};
use crate::cga::side::Role;
use crate::ciao_chart::{self, CellMap};
use crate::world::episode::{Model, Start};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// One trial's CIAO matrix, growing as its co-evolution records champions.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct CiaoGrid {
    model: Model,
    starts: Vec<Start>,
    trial: u32,
    generations: Vec<u32>,
    predators: Vec<Chromosome>,
    prey: Vec<Chromosome>,
    /// Row-major over `generations`, grown as champions come: None until computed.
    rates: Vec<Option<f64>>,
    /// The size of the square of computed cells in the lower left (rows and columns
    /// 0..done).
    done: usize,
    evaluator: Evaluator,
    cells: Vec<CellMap>,
}

impl CiaoGrid {
    fn n(&self) -> usize {
        self.generations.len()
    }

    /// Regrows the row-major matrix to `n` champions, keeping the computed cells.
    fn regrow(&mut self, n: usize) {
        let old = self.n();
        let mut rates = vec![None; n * n];
        for i in 0..old {
            for j in 0..old {
                rates[i * n + j] = self.rates[i * old + j];
            }
        }
        self.rates = rates;
    }

    /// The first cell not yet computed: the next champion's row, then its column.
    fn next_cell(&self) -> Option<(usize, usize)> {
        let (n, k) = (self.n(), self.done);
        if k >= n {
            return None;
        }
        (0..=k)
            .map(|j| (k, j))
            .chain((0..k).map(|i| (i, k)))
            .find(|&(i, j)| self.rates[i * n + j].is_none())
    }

    /// The computed square as a [`Ciao`].
    fn square(&self) -> Ciao {
        let (n, k) = (self.n(), self.done);
        let mut capture_rates = Vec::with_capacity(k * k);
        for i in 0..k {
            for j in 0..k {
                capture_rates.push(self.rates[i * n + j].unwrap_or(0.0));
            }
        }
        Ciao {
            generations: self.generations[..k].to_vec(),
            capture_rates,
        }
    }
}

#[wasm_bindgen]
impl CiaoGrid {
    /// The matrix of trial `trial` (0-based) of `run`, a co-evolution; nothing
    /// computed yet (call [`CiaoGrid::sync`] and [`CiaoGrid::advance`]).
    #[wasm_bindgen(constructor)]
    pub fn new(run: &Run, trial: u32) -> Result<CiaoGrid, JsError> {
        if run.setup() != Setup::Coevolution {
            return Err(js_error(
                "Only a co-evolution has a CIAO matrix: choose \"Co-evolve predator and prey\".",
            ));
        }
        let world = run.world(trial)?;
        Ok(CiaoGrid {
            model: Model::new(run.config()),
            starts: world.fixed_starts().to_vec(),
            trial,
            generations: Vec::new(),
            predators: Vec::new(),
            prey: Vec::new(),
            rates: Vec::new(),
            done: 0,
            evaluator: Evaluator::default(),
            cells: Vec::new(),
        })
    }

    /// Takes the champions `run` has recorded since: those of every generation both
    /// populations evaluated on the fixed positions; returns how many champions there
    /// are now.
    pub fn sync(&mut self, run: &Run) -> u32 {
        let predators = run.histories_of(Role::Predator);
        let prey = run.histories_of(Role::Prey);
        let (Some(p), Some(q)) = (
            predators.get(self.trial as usize),
            prey.get(self.trial as usize),
        ) else {
            return self.n() as u32;
        };
        let mut added = Vec::new();
        for (a, b) in p.iter().zip(q.iter()) {
            let fixed = a.fixed.is_some() && b.fixed.is_some() && a.generation == b.generation;
            if fixed && !self.generations.contains(&a.generation) {
                added.push((a.generation, a.best_chromosome, b.best_chromosome));
            }
        }
        if !added.is_empty() {
            let n = self.n() + added.len();
            self.regrow(n);
            for (g, a, b) in added {
                self.generations.push(g);
                self.predators.push(a);
                self.prey.push(b);
            }
        }
        self.n() as u32
    }

    /// Computes cells for about `budget_ms` milliseconds (at least one, if any is
    /// left); returns how many it computed.
    pub fn advance(&mut self, budget_ms: f64) -> u32 {
        let t0 = now_ms();
        let mut computed = 0;
        let mut out = [Evaluation::default()];
        while let Some((i, j)) = self.next_cell() {
            Ciao::row(
                &self.model,
                &self.predators[i],
                &self.prey[j..=j],
                &self.starts,
                &mut self.evaluator,
                &mut out,
            );
            let n = self.n();
            self.rates[i * n + j] = Some(out[0].capture_rate());
            computed += 1;
            while self.done_row() {
                self.done += 1;
            }
            if t0 == 0.0 || now_ms() - t0 >= budget_ms {
                break;
            }
        }
        computed
    }

    /// Champions per side so far.
    pub fn champions(&self) -> u32 {
        self.n() as u32
    }

    /// The size of the square computed so far (the matrix drawn).
    pub fn computed(&self) -> u32 {
        self.done as u32
    }

    /// Whether every champion's row and column are computed.
    pub fn is_complete(&self) -> bool {
        self.done == self.n()
    }

    /// The champions' generations, ascending (a `Uint32Array`).
    pub fn generations(&self) -> Vec<u32> {
        self.generations.clone()
    }

    /// The capture rate of predator champion `i` against prey champion `j` (indices
    /// into `generations`), undefined until computed.
    pub fn capture_rate(&self, i: usize, j: usize) -> Option<f64> {
        let n = self.n();
        if i < n && j < n {
            self.rates[i * n + j]
        } else {
            None
        }
    }

    /// The predator champion of row `i`.
    pub fn predator(&self, i: usize) -> Result<Policy, JsError> {
        self.predators
            .get(i)
            .map(|&c| Policy::of(c))
            .ok_or_else(|| js_error(format!("There is no champion {i}.")))
    }

    /// The prey champion of column `j`.
    pub fn prey(&self, j: usize) -> Result<Policy, JsError> {
        self.prey
            .get(j)
            .map(|&c| Policy::of(c))
            .ok_or_else(|| js_error(format!("There is no champion {j}.")))
    }

    /// Draws the computed square on `canvas` (`width`×`height` CSS pixels at `dpr`),
    /// as the CLI's `ciao.svg` draws a trial's panel.
    pub fn draw(
        &mut self,
        canvas: HtmlCanvasElement,
        width: u32,
        height: u32,
        dpr: f64,
    ) -> Result<(), JsError> {
        let area = canvas_area(canvas, width.max(120), height.max(120), dpr, "CIAO")?;
        let square = self.square();
        let title = format!("trial {}", self.trial + 1);
        self.cells = ciao_chart::draw(&area, &[(title, &square)]).map_err(js_error)?;
        Ok(())
    }

    /// The cell drawn under CSS pixel (`x`, `y`) of the canvas: `[i, j]` (predator
    /// champion, prey champion), or empty where there is none.
    pub fn cell_at(&self, x: f64, y: f64) -> Vec<u32> {
        self.cells
            .first()
            .and_then(|m| m.cell_at(x, y))
            .filter(|&(i, j)| i < self.done && j < self.done)
            .map_or(Vec::new(), |(i, j)| vec![i as u32, j as u32])
    }
}

impl CiaoGrid {
    /// Whether the row and column of champion `done` are all computed.
    fn done_row(&self) -> bool {
        let (n, k) = (self.n(), self.done);
        k < n
            && (0..=k).all(|j| self.rates[k * n + j].is_some())
            && (0..k).all(|i| self.rates[i * n + k].is_some())
    }
}
