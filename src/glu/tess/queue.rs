//! The sweep's event queue, as libGLU's `priorityq.c` keeps it: the
//! polygon's vertices sorted once (its quicksort, with its pseudo-random
//! pivots, then insertion sort for short runs), and a binary heap for the
//! intersections the sweep adds. Vertices that compare equal are merged by
//! the sweep in the order this queue hands them out, so the order of ties is
//! libGLU's too. Handles: `-(i + 1)` for the sorted array's slot `i`, heap
//! handles from 1.

use super::mesh::{Id, NIL};

/// The queue; `leq` (passed to every call) orders two vertices.
#[derive(Default)]
pub struct Queue {
    /// The vertices inserted before [`Queue::init`]; deleted ones are `NIL`.
    keys: Vec<Id>,
    /// Slots of `keys`, sorted from last to first.
    order: Vec<usize>,
    /// How many of `order` are still queued.
    size: usize,
    initialized: bool,
    heap: Heap,
}

#[derive(Default)]
struct Heap {
    /// Heap position (from 1) → handle.
    nodes: Vec<usize>,
    /// Handle → (key, position or next free handle).
    handles: Vec<(Id, usize)>,
    size: usize,
    free_list: usize,
}

impl Queue {
    pub fn insert(&mut self, key: Id, leq: &impl Fn(Id, Id) -> bool) -> i64 {
        if self.initialized {
            return self.heap.insert(key, leq) as i64;
        }
        self.keys.push(key);
        -(self.keys.len() as i64)
    }

    /// Sorts what was inserted (`pqSortInit`).
    pub fn init(&mut self, leq: &impl Fn(Id, Id) -> bool) {
        let keys = &self.keys;
        let gt = |a: usize, b: usize| !leq(keys[a], keys[b]);
        let lt = |a: usize, b: usize| !leq(keys[b], keys[a]);
        let mut order: Vec<usize> = (0..keys.len()).collect();
        // Positions are signed, as libGLU's pointers: a partition may end
        // one before its run.
        let mut stack: Vec<(isize, isize)> = vec![(0, order.len() as isize - 1)];
        let mut seed: u64 = 2016473283;
        let at = |order: &[usize], k: isize| order[k as usize];
        while let Some((mut p, mut r)) = stack.pop() {
            while r > p + 10 {
                seed = seed.wrapping_mul(1539415821).wrapping_add(1);
                let i = p + (seed % (r - p + 1) as u64) as isize;
                let piv = at(&order, i);
                order[i as usize] = at(&order, p);
                order[p as usize] = piv;
                let (mut i, mut j) = (p - 1, r + 1);
                loop {
                    loop {
                        i += 1;
                        if !gt(at(&order, i), piv) {
                            break;
                        }
                    }
                    loop {
                        j -= 1;
                        if !lt(at(&order, j), piv) {
                            break;
                        }
                    }
                    order.swap(i as usize, j as usize);
                    if i >= j {
                        break;
                    }
                }
                order.swap(i as usize, j as usize);
                if i - p < r - j {
                    stack.push((j + 1, r));
                    r = i - 1;
                } else {
                    stack.push((p, i - 1));
                    p = j + 1;
                }
            }
            for i in p + 1..=r {
                let piv = at(&order, i);
                let mut j = i;
                while j > p && lt(at(&order, j - 1), piv) {
                    order[j as usize] = at(&order, j - 1);
                    j -= 1;
                }
                order[j as usize] = piv;
            }
        }
        self.size = order.len();
        self.order = order;
        self.initialized = true;
        self.heap.nodes = vec![1, 0];
        self.heap.handles = vec![(NIL, 0), (NIL, 0)];
    }

    fn sorted_min(&self) -> Option<Id> {
        (self.size > 0).then(|| self.keys[self.order[self.size - 1]])
    }

    pub fn minimum(&self, leq: &impl Fn(Id, Id) -> bool) -> Option<Id> {
        let Some(sort_min) = self.sorted_min() else { return self.heap.minimum() };
        match self.heap.minimum() {
            Some(heap_min) if leq(heap_min, sort_min) => Some(heap_min),
            _ => Some(sort_min),
        }
    }

    pub fn extract_min(&mut self, leq: &impl Fn(Id, Id) -> bool) -> Option<Id> {
        let Some(sort_min) = self.sorted_min() else { return self.heap.extract_min(leq) };
        if let Some(heap_min) = self.heap.minimum()
            && leq(heap_min, sort_min)
        {
            return self.heap.extract_min(leq);
        }
        loop {
            self.size -= 1;
            if !(self.size > 0 && self.keys[self.order[self.size - 1]] == NIL) {
                break;
            }
        }
        Some(sort_min)
    }

    pub fn delete(&mut self, handle: i64, leq: &impl Fn(Id, Id) -> bool) {
        if handle >= 0 {
            return self.heap.delete(handle as usize, leq);
        }
        let slot = (-(handle + 1)) as usize;
        self.keys[slot] = NIL;
        while self.size > 0 && self.keys[self.order[self.size - 1]] == NIL {
            self.size -= 1;
        }
    }
}

impl Heap {
    fn key(&self, position: usize) -> Id {
        self.handles[self.nodes[position]].0
    }

    fn minimum(&self) -> Option<Id> {
        (self.size > 0).then(|| self.key(1))
    }

    fn float_down(&mut self, mut curr: usize, leq: &impl Fn(Id, Id) -> bool) {
        let h_curr = self.nodes[curr];
        loop {
            let mut child = curr << 1;
            if child < self.size && leq(self.key(child + 1), self.key(child)) {
                child += 1;
            }
            if child > self.size || leq(self.handles[h_curr].0, self.key(child)) {
                self.nodes[curr] = h_curr;
                self.handles[h_curr].1 = curr;
                break;
            }
            let h_child = self.nodes[child];
            self.nodes[curr] = h_child;
            self.handles[h_child].1 = curr;
            curr = child;
        }
    }

    fn float_up(&mut self, mut curr: usize, leq: &impl Fn(Id, Id) -> bool) {
        let h_curr = self.nodes[curr];
        loop {
            let parent = curr >> 1;
            let h_parent = self.nodes[parent];
            if parent == 0 || leq(self.handles[h_parent].0, self.handles[h_curr].0) {
                self.nodes[curr] = h_curr;
                self.handles[h_curr].1 = curr;
                break;
            }
            self.nodes[curr] = h_parent;
            self.handles[h_parent].1 = curr;
            curr = parent;
        }
    }

    fn insert(&mut self, key: Id, leq: &impl Fn(Id, Id) -> bool) -> usize {
        self.size += 1;
        let curr = self.size;
        if self.nodes.len() <= curr {
            self.nodes.resize(curr + 1, 0);
        }
        let handle = if self.free_list == 0 {
            curr
        } else {
            let h = self.free_list;
            self.free_list = self.handles[h].1;
            h
        };
        if self.handles.len() <= handle {
            self.handles.resize(handle + 1, (NIL, 0));
        }
        self.nodes[curr] = handle;
        self.handles[handle] = (key, curr);
        self.float_up(curr, leq);
        handle
    }

    fn extract_min(&mut self, leq: &impl Fn(Id, Id) -> bool) -> Option<Id> {
        if self.size == 0 {
            return None;
        }
        let h_min = self.nodes[1];
        let min = self.handles[h_min].0;
        self.nodes[1] = self.nodes[self.size];
        let h1 = self.nodes[1];
        self.handles[h1].1 = 1;
        self.handles[h_min] = (NIL, self.free_list);
        self.free_list = h_min;
        self.size -= 1;
        if self.size > 0 {
            self.float_down(1, leq);
        }
        Some(min)
    }

    fn delete(&mut self, handle: usize, leq: &impl Fn(Id, Id) -> bool) {
        let curr = self.handles[handle].1;
        self.nodes[curr] = self.nodes[self.size];
        let hc = self.nodes[curr];
        self.handles[hc].1 = curr;
        self.size -= 1;
        if curr <= self.size {
            if curr <= 1 || leq(self.key(curr >> 1), self.key(curr)) {
                self.float_down(curr, leq);
            } else {
                self.float_up(curr, leq);
            }
        }
        self.handles[handle] = (NIL, self.free_list);
        self.free_list = handle;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hands_out_sorted_and_heaped_keys_in_order() {
        let leq = |a: Id, b: Id| a % 97 <= b % 97;
        let mut q = Queue::default();
        let mut handles = Vec::new();
        for k in 0..300u32 {
            handles.push(q.insert(k * 37 % 1000, &leq));
        }
        q.init(&leq);
        q.delete(handles[5], &leq);
        let h = q.insert(3, &leq);
        q.insert(50, &leq);
        q.delete(h, &leq);
        let mut last = 0;
        let mut count = 0;
        while let Some(k) = q.extract_min(&leq) {
            assert!(last <= k % 97);
            last = k % 97;
            count += 1;
        }
        assert_eq!(count, 300);
    }
}
