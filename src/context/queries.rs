//! Occlusion queries (GL 1.5, `GL_ARB_occlusion_query`): between
//! `glBeginQuery(GL_SAMPLES_PASSED, id)` and `glEndQuery` every fragment
//! that passes all the per-fragment tests is counted (each sample of a
//! multisample buffer, once for a fragment drawn into both colour buffers),
//! and the count becomes the query's result. Drawing is synchronous, so a
//! result is available as soon as its query has ended. The errors are
//! those of Mesa's `queryobj.c` for a compatibility context.

use super::Context;
use crate::consts::*;
use crate::state::error::GlError;
use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

/// A context's query objects.
#[derive(Debug, Default)]
pub struct Queries {
    /// Queries that have been begun at least once, by name, with their
    /// latest result (a name only generated is not an object yet: it is no
    /// query to `glIsQuery`, as in Mesa, which marks objects "ever bound").
    results: BTreeMap<u32, u64>,
    /// The name `glGenQueries` hands out next (names are not reused, as
    /// Mesa's hash table gives the ones above the largest it has given).
    next: u32,
    /// The active query's name and the counter its draws add to.
    active: Option<(u32, Arc<AtomicU64>)>,
}

impl Queries {
    /// The counter draws add to now, if a query is active.
    pub(super) fn counter(&self) -> Option<Arc<AtomicU64>> {
        self.active.as_ref().map(|(_, c)| c.clone())
    }

    /// End the active query, its count becoming the result.
    fn end(&mut self) {
        if let Some((id, counter)) = self.active.take() {
            self.results.insert(id, counter.load(Ordering::Relaxed));
        }
    }
}

/// The only query target of GL 1.5.
fn valid_target(target: u32) -> bool {
    target == GL_SAMPLES_PASSED
}

impl Context {
    /// `glGenQueries`: `n` new names, consecutive (none on error; no
    /// storage is made for them, so any `n` costs nothing here).
    pub fn gen_queries(&mut self, n: i32) -> std::ops::Range<u32> {
        if !self.outside_begin_end() {
            return 0..0;
        }
        let Ok(n) = u32::try_from(n) else {
            self.error.set(GlError::InvalidValue);
            return 0..0;
        };
        let q = &mut self.queries;
        let first = q.next.max(1);
        let Some(end) = first.checked_add(n) else {
            self.error.set(GlError::OutOfMemory);
            return 0..0;
        };
        q.next = end;
        first..end
    }

    /// `glDeleteQueries` (an active query is ended first; 0 and unknown
    /// names are ignored).
    pub fn delete_queries(&mut self, ids: &[u32]) {
        if !self.outside_begin_end() {
            return;
        }
        let q = &mut self.queries;
        for id in ids {
            if q.active.as_ref().is_some_and(|(a, _)| a == id) {
                q.end();
            }
            q.results.remove(id);
        }
    }

    /// `glIsQuery`.
    pub fn is_query(&mut self, id: u32) -> bool {
        self.outside_begin_end() && self.queries.results.contains_key(&id)
    }

    /// `glBeginQuery`.
    pub fn begin_query(&mut self, target: u32, id: u32) {
        compile!(self; |c| c.begin_query(target, id));
        if !self.outside_begin() {
            return;
        }
        if !valid_target(target) {
            return self.error.set(GlError::InvalidEnum);
        }
        // Name 0, or a query already active (this one or another).
        if id == 0 || self.queries.active.is_some() {
            return self.error.set(GlError::InvalidOperation);
        }
        // A compatibility context takes names glGenQueries did not give.
        self.queries.results.insert(id, 0);
        self.queries.active = Some((id, Arc::new(AtomicU64::new(0))));
    }

    /// `glEndQuery`.
    pub fn end_query(&mut self, target: u32) {
        compile!(self; |c| c.end_query(target));
        if !self.outside_begin() {
            return;
        }
        if !valid_target(target) {
            return self.error.set(GlError::InvalidEnum);
        }
        if self.queries.active.is_none() {
            return self.error.set(GlError::InvalidOperation);
        }
        self.queries.end();
    }

    /// `glGetQueryiv`.
    pub fn get_query(&mut self, target: u32, pname: u32) -> Option<i64> {
        if !self.outside_begin_end() {
            return None;
        }
        if !valid_target(target) {
            self.error.set(GlError::InvalidEnum);
            return None;
        }
        match pname {
            GL_CURRENT_QUERY => Some(self.queries.active.as_ref().map_or(0, |(id, _)| *id as i64)),
            // llvmpipe's occlusion counter (st/mesa's `QueryCounterBits`).
            GL_QUERY_COUNTER_BITS => Some(64),
            _ => {
                self.error.set(GlError::InvalidEnum);
                None
            }
        }
    }

    /// `glGetQueryObject{i,ui}v`: the result, or whether it is available
    /// (always: drawing is done when the call returns).
    pub fn get_query_object(&mut self, id: u32, pname: u32) -> Option<u64> {
        if !self.outside_begin_end() {
            return None;
        }
        let active = self.queries.active.as_ref().is_some_and(|(a, _)| *a == id);
        let Some(&result) = self.queries.results.get(&id).filter(|_| !active) else {
            self.error.set(GlError::InvalidOperation);
            return None;
        };
        match pname {
            GL_QUERY_RESULT => Some(result),
            GL_QUERY_RESULT_AVAILABLE => Some(1),
            _ => {
                self.error.set(GlError::InvalidEnum);
                None
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::Gl;
    use crate::state::enums::{ColorBuffer, PrimitiveMode};

    /// Samples passed drawing a 6×4-pixel rectangle (pixel centres inside
    /// (1, 1)–(7, 5) of an 8×8 window, in window coordinates).
    fn count_rectangle(c: &mut Context) -> Option<u64> {
        let q = c.gen_queries(1).start;
        c.begin_query(GL_SAMPLES_PASSED, q);
        c.begin(PrimitiveMode::Quads);
        for (x, y) in [(-0.75, -0.75), (0.75, -0.75), (0.75, 0.25), (-0.75, 0.25)] {
            c.vertex3(x, y, 0.0);
        }
        c.end();
        c.end_query(GL_SAMPLES_PASSED);
        c.get_query_object(q, GL_QUERY_RESULT)
    }

    #[test]
    fn a_fragment_drawn_into_both_colour_buffers_counts_once() {
        let mut c = Context::new(8, 8);
        assert_eq!(count_rectangle(&mut c), Some(24));
        c.set_double_buffered(true);
        c.draw_buffer(ColorBuffer::FrontAndBack);
        assert_eq!(count_rectangle(&mut c), Some(24));
        c.draw_buffer(ColorBuffer::None);
        assert_eq!(count_rectangle(&mut c), Some(24));
        assert_eq!(c.get_error(), GL_NO_ERROR);
    }

    #[test]
    fn names_run_out_without_wrapping() {
        let mut c = Context::new(4, 4);
        assert_eq!(c.gen_queries(2), 1..3);
        assert_eq!(c.gen_queries(i32::MAX), 3..(i32::MAX as u32 + 3));
        assert_eq!(c.gen_queries(i32::MAX), 0..0);
        assert_eq!(c.get_error(), GL_OUT_OF_MEMORY);
        assert_eq!(c.gen_queries(-1), 0..0);
        assert_eq!(c.get_error(), GL_INVALID_VALUE);
    }
}
