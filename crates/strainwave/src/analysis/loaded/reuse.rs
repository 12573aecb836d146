//! What one solve leaves for the next on the same model: the base problem of the balls
//! and bore hats at the last generator and cage angles (a load step at the same angle
//! takes it as it is), and finished solves' compliance matrices (whose every entry the
//! next solve writes, so their storage saves the allocation and its zeroing).
//! Threads share both: each is a lock held only to take or to put.

use std::sync::{Arc, Mutex, PoisonError};

use faer::Mat;

use crate::analysis::complementarity::Problem;

/// The last base problem, keyed by the bits of (cam amplitude, cage angle, hat offset).
#[derive(Debug, Default)]
pub(super) struct BaseMemo(Mutex<Option<([u64; 3], Arc<Problem>)>>);

impl BaseMemo {
    /// The base problem at `key`, from the memo or `build`, which then replaces it.
    pub(super) fn get(&self, key: [f64; 3], build: impl FnOnce() -> Problem) -> Arc<Problem> {
        let bits = key.map(f64::to_bits);
        let lock = || self.0.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some((k, p)) = lock().as_ref() {
            if *k == bits {
                return Arc::clone(p);
            }
        }
        let problem = Arc::new(build());
        *lock() = Some((bits, Arc::clone(&problem)));
        problem
    }
}

impl Clone for BaseMemo {
    fn clone(&self) -> Self {
        BaseMemo(Mutex::new(
            self.0
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .clone(),
        ))
    }
}

/// Finished solves' compliance matrices, at most [`POOL_SIZE`] of them.
#[derive(Debug, Default)]
pub(super) struct MatrixPool(Mutex<Vec<Mat<f64>>>);

/// Matrices the pool keeps: one per solve that runs at once on two cores, and some.
const POOL_SIZE: usize = 4;

impl MatrixPool {
    /// A matrix to write over (of any size), if the pool has one.
    pub(super) fn take(&self) -> Option<Mat<f64>> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner).pop()
    }

    /// Gives a finished solve's matrix back.
    pub(super) fn put(&self, m: Mat<f64>) {
        let mut pool = self.0.lock().unwrap_or_else(PoisonError::into_inner);
        if pool.len() < POOL_SIZE {
            pool.push(m);
        }
    }
}

impl Clone for MatrixPool {
    /// An empty pool: the storage is a cache, not part of the model.
    fn clone(&self) -> Self {
        MatrixPool::default()
    }
}
