//! [`CiaoGrid`]: a co-evolution's CIAO matrix ([`GrowingCiao`], docs/model.md section 10)
//! computed a cell at a time within a time budget a frame, drawn as the CLI's `ciao.svg`.

use super::plot::canvas_area;
use super::{js_error, now_ms, Policy, Run};
use crate::cga::ciao::GrowingCiao;
use crate::ciao_chart::{self, CellMap};
use crate::run_view::RunViewError;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

/// One trial's CIAO matrix, growing as its co-evolution records champions.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct CiaoGrid {
    grid: GrowingCiao,
    trial: u32,
    /// Where the last drawing put each cell.
    cells: Vec<CellMap>,
}

#[wasm_bindgen]
impl CiaoGrid {
    /// The matrix of trial `trial` (0-based) of `run`, a co-evolution; nothing
    /// computed yet (call [`CiaoGrid::sync`] and [`CiaoGrid::advance`]).
    #[wasm_bindgen(constructor)]
    pub fn new(run: &Run, trial: u32) -> Result<CiaoGrid, JsError> {
        let grid = run.0.ciao(trial).map_err(|e| match e {
            RunViewError::NotCoevolution => {
                js_error(format!("{e}: choose \"Co-evolve predator and prey\"."))
            }
            e => js_error(e),
        })?;
        let cells = Vec::new();
        Ok(CiaoGrid { grid, trial, cells })
    }

    /// Takes the champions `run` has recorded since; returns how many there are now.
    pub fn sync(&mut self, run: &Run) -> u32 {
        run.0.sync_ciao(&mut self.grid, self.trial) as u32
    }

    /// Computes cells for about `budget_ms` milliseconds (at least one, if any is
    /// left); returns how many it computed.
    pub fn advance(&mut self, budget_ms: f64) -> u32 {
        let t0 = now_ms();
        let mut computed = 0;
        while self.grid.compute_cell() {
            computed += 1;
            if t0 == 0.0 || now_ms() - t0 >= budget_ms {
                break;
            }
        }
        computed
    }

    /// Whether every champion's row and column are computed.
    pub fn is_complete(&self) -> bool {
        self.grid.is_complete()
    }

    /// The size of the square computed so far: a cheap read for each frame.
    pub fn computed(&self) -> u32 {
        self.grid.computed() as u32
    }

    /// The square computed so far, as one plain object ([`CiaoView`](crate::cga::ciao::CiaoView):
    /// `square.generations`, `square.capture_rates` row-major, `summary`).
    pub fn view(&self) -> Result<JsValue, JsError> {
        super::plain(&self.grid.view())
    }

    /// The pair of cell (`i`, `j`): `[predator champion i, prey champion j]`.
    pub fn pair(&self, i: usize, j: usize) -> Result<Vec<Policy>, JsError> {
        let pair = self.grid.predator(i).zip(self.grid.prey(j));
        let (p, q) = pair.ok_or_else(|| js_error(format!("There is no cell ({i}, {j}).")))?;
        Ok(vec![Policy(p), Policy(q)])
    }

    /// Draws the computed square on `canvas` (`width`×`height` CSS pixels at `dpr`), with
    /// cell (`row`, `column`) outlined when both are given (the pair chosen to replay).
    pub fn draw(
        &mut self,
        canvas: HtmlCanvasElement,
        width: u32,
        height: u32,
        dpr: f64,
        row: Option<u32>,
        column: Option<u32>,
    ) -> Result<(), JsError> {
        let area = canvas_area(canvas, width.max(120), height.max(120), dpr, "CIAO")?;
        let (square, title) = (self.grid.square(), format!("trial {}", self.trial + 1));
        let marked = row.zip(column).map(|(i, j)| (i as usize, j as usize));
        self.cells =
            ciao_chart::draw_marked(&area, &[(title, &square)], marked).map_err(js_error)?;
        Ok(())
    }

    /// The cell drawn under CSS pixel (`x`, `y`) of the canvas: `[i, j]` (predator
    /// champion, prey champion), or empty where there is none.
    pub fn cell_at(&self, x: f64, y: f64) -> Vec<u32> {
        let done = self.grid.computed();
        let cell = self.cells.first().and_then(|m| m.cell_at(x, y));
        let cell = cell.filter(|&(i, j)| i < done && j < done);
        cell.map_or(Vec::new(), |(i, j)| vec![i as u32, j as u32])
    }
}
