//! [`Chunked`]: a growable array in fixed-size chunks. Growth never copies and never leaves more
//! than one partly used chunk, so the octree's real memory stays close to what it stores
//! (a `Vec` doubling its capacity can hold up to twice that). Written here because the need is
//! twenty lines: index, push, clear, bytes.
//!
//! Entry points: [`Chunked`] (`push`, indexing, `iter`, `clear`, `heap_bytes`).

use std::ops::{Index, IndexMut};

/// Elements per chunk (a power of two).
const CHUNK_BITS: u32 = 12;
const CHUNK: usize = 1 << CHUNK_BITS;

/// A growable array of `T` stored in chunks of 4096 elements.
#[derive(Clone, Debug)]
pub(crate) struct Chunked<T> {
    chunks: Vec<Vec<T>>,
    len: usize,
}

impl<T> Default for Chunked<T> {
    fn default() -> Self {
        Chunked {
            chunks: Vec::new(),
            len: 0,
        }
    }
}

impl<T> Chunked<T> {
    /// Number of elements.
    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    /// Appends an element.
    #[inline]
    pub fn push(&mut self, item: T) {
        if self.len % CHUNK == 0 {
            self.chunks.push(Vec::with_capacity(CHUNK));
        }
        self.chunks.last_mut().expect("a chunk exists").push(item);
        self.len += 1;
    }

    /// Removes every element and frees the chunks.
    pub fn clear(&mut self) {
        self.chunks.clear();
        self.len = 0;
    }

    /// The elements in index order.
    pub fn iter(&self) -> impl Iterator<Item = &T> {
        self.chunks.iter().flatten()
    }

    /// The elements in index order, mutably.
    pub fn iter_mut(&mut self) -> impl Iterator<Item = &mut T> {
        self.chunks.iter_mut().flatten()
    }

    /// Bytes allocated (chunks and the chunk table).
    pub fn heap_bytes(&self) -> usize {
        self.chunks.len() * CHUNK * std::mem::size_of::<T>()
            + self.chunks.capacity() * std::mem::size_of::<Vec<T>>()
    }
}

impl<T> Index<usize> for Chunked<T> {
    type Output = T;
    #[inline]
    fn index(&self, i: usize) -> &T {
        &self.chunks[i >> CHUNK_BITS][i & (CHUNK - 1)]
    }
}

impl<T> IndexMut<usize> for Chunked<T> {
    #[inline]
    fn index_mut(&mut self, i: usize) -> &mut T {
        &mut self.chunks[i >> CHUNK_BITS][i & (CHUNK - 1)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_index_clear() {
        let mut c = Chunked::default();
        for i in 0..10_000u32 {
            c.push(i);
        }
        assert_eq!(c.len(), 10_000);
        assert_eq!(c[4095], 4095);
        assert_eq!(c[4096], 4096);
        c[9999] = 7;
        assert_eq!(c[9999], 7);
        assert_eq!(c.iter().nth(4097), Some(&4097));
        c.iter_mut().for_each(|x| *x += 1);
        assert_eq!(c[0], 1);
        assert_eq!(
            c.heap_bytes(),
            3 * 4096 * 4 + c.chunks.capacity() * std::mem::size_of::<Vec<u32>>()
        );
        c.clear();
        assert_eq!(c.len(), 0);
    }
}
