//! What one solve leaves for the next on the same model: the base problem of the balls
//! and bore hats at the last generator and cage angles (a load step at the same angle
//! takes it as it is), and finished solves' compliance matrices (whose every entry the
//! next solve writes, so their storage saves the allocation and its zeroing).
//! Threads share both: each is a lock held only to take or to put. A clone of the model
//! starts with both empty.

use std::sync::{Arc, Mutex, OnceLock, PoisonError};

use faer::Mat;

use crate::analysis::complementarity::Problem;

/// A base problem of the balls and bore hats, with its block of the half turn's
/// canonical nodes built at first need
/// ([`super::LoadedModel::reduced_compliance`]): neither depends on the load or the round.
#[derive(Debug)]
pub(super) struct Base {
    /// The base problem.
    pub(super) problem: Problem,
    /// The compliance of its canonical balls and bore nodes.
    pub(super) canonical: OnceLock<Mat<f64>>,
}

/// The last base problem, keyed by the bits of (cam amplitude, cage angle, hat offset).
#[derive(Debug, Default)]
pub(super) struct BaseMemo(Mutex<Option<([u64; 3], Arc<Base>)>>);

impl BaseMemo {
    /// The base problem at `key`, from the memo or `build`, which then replaces it.
    pub(super) fn get(&self, key: [f64; 3], build: impl FnOnce() -> Problem) -> Arc<Base> {
        let bits = key.map(f64::to_bits);
        let lock = || self.0.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some((k, p)) = lock().as_ref() {
            if *k == bits {
                return Arc::clone(p);
            }
        }
        let base = Arc::new(Base {
            problem: build(),
            canonical: OnceLock::new(),
        });
        *lock() = Some((bits, Arc::clone(&base)));
        base
    }
}

impl Clone for BaseMemo {
    fn clone(&self) -> Self {
        BaseMemo::default()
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
