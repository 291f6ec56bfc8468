//! Index structure of the XLVIN local planning tree: a complete `A`-ary tree of depth
//! `K` in BFS numbering.
//!
//! Root 0; the children of node `i` are `A*i + 1 ..= A*i + A`, reached by actions
//! `0..A`; level `l` occupies `[(A^l - 1)/(A - 1), (A^(l+1) - 1)/(A - 1))` (for `A = 1`:
//! node `l`). Consequently the internal nodes are exactly `0..I` and their children,
//! in order, exactly `1..N`: gathering the children of all internal nodes is one
//! slice `1..N` reshaped to `[I, A]`.

use std::ops::Range;

/// A complete `arity`-ary tree of depth `depth` (levels `0..=depth`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TreeIndex {
    arity: usize,
    depth: usize,
    level_offsets: Vec<usize>,
}

/// Errors of [`TreeIndex::new`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TreeError {
    /// Arity 0.
    #[error("a tree needs arity >= 1")]
    ZeroArity,
    /// The node count does not fit in `usize`.
    #[error("a tree of arity {arity} and depth {depth} has too many nodes")]
    TooLarge {
        /// Arity.
        arity: usize,
        /// Depth.
        depth: usize,
    },
}

impl TreeIndex {
    /// The tree of `arity` children per internal node and levels `0..=depth`.
    pub fn new(arity: usize, depth: usize) -> Result<Self, TreeError> {
        if arity == 0 {
            return Err(TreeError::ZeroArity);
        }
        let mut level_offsets = Vec::with_capacity(depth + 2);
        let (mut offset, mut width) = (0usize, 1usize);
        level_offsets.push(0);
        for l in 0..=depth {
            offset = offset
                .checked_add(width)
                .ok_or(TreeError::TooLarge { arity, depth })?;
            level_offsets.push(offset);
            if l < depth {
                width = width
                    .checked_mul(arity)
                    .ok_or(TreeError::TooLarge { arity, depth })?;
            }
        }
        Ok(Self {
            arity,
            depth,
            level_offsets,
        })
    }

    /// Children per internal node (`|A|`).
    pub fn arity(&self) -> usize {
        self.arity
    }

    /// Depth `K` (the number of levels is `K + 1`).
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// Total number of nodes `N`.
    pub fn num_nodes(&self) -> usize {
        self.level_offsets[self.depth + 1]
    }

    /// Number of internal nodes `I` (all nodes above the last level): they are `0..I`.
    pub fn num_internal(&self) -> usize {
        self.level_offsets[self.depth]
    }

    /// Level offsets, length `K + 2`: level `l` is `offsets[l]..offsets[l + 1]`.
    pub fn level_offsets(&self) -> &[usize] {
        &self.level_offsets
    }

    /// Nodes of level `l`.
    pub fn level_range(&self, l: usize) -> Range<usize> {
        self.level_offsets[l]..self.level_offsets[l + 1]
    }

    /// Level of `node`.
    pub fn level_of(&self, node: usize) -> usize {
        assert!(node < self.num_nodes(), "node {node} out of range");
        self.level_offsets.partition_point(|&o| o <= node) - 1
    }

    /// Parent of `node` (`None` for the root).
    pub fn parent(&self, node: usize) -> Option<usize> {
        assert!(node < self.num_nodes(), "node {node} out of range");
        (node > 0).then(|| (node - 1) / self.arity)
    }

    /// Action on the edge from the parent of `node` to `node` (`None` for the root).
    pub fn edge_action(&self, node: usize) -> Option<usize> {
        assert!(node < self.num_nodes(), "node {node} out of range");
        (node > 0).then(|| (node - 1) % self.arity)
    }

    /// Children of `node` (empty for leaves).
    pub fn children(&self, node: usize) -> Range<usize> {
        assert!(node < self.num_nodes(), "node {node} out of range");
        if node < self.num_internal() {
            self.arity * node + 1..self.arity * node + self.arity + 1
        } else {
            0..0
        }
    }

    /// Parents of nodes `1..N`, in order (`parents()[i - 1]` is the parent of `i`).
    pub fn parents(&self) -> Vec<usize> {
        (1..self.num_nodes())
            .map(|i| (i - 1) / self.arity)
            .collect()
    }

    /// Edge actions of nodes `1..N`, in order.
    pub fn edge_actions(&self) -> Vec<usize> {
        (1..self.num_nodes())
            .map(|i| (i - 1) % self.arity)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binary_tree_of_depth_two() {
        let t = TreeIndex::new(2, 2).unwrap();
        assert_eq!(t.level_offsets(), &[0, 1, 3, 7]);
        assert_eq!((t.num_nodes(), t.num_internal()), (7, 3));
        assert_eq!(t.children(1), 3..5);
        assert_eq!(t.children(4), 0..0);
        assert_eq!(t.parents(), vec![0, 0, 1, 1, 2, 2]);
        assert_eq!(t.edge_actions(), vec![0, 1, 0, 1, 0, 1]);
        assert_eq!((t.level_of(0), t.level_of(2), t.level_of(6)), (0, 1, 2));
    }

    #[test]
    fn internal_children_are_exactly_nodes_one_to_n() {
        for (a, k) in [(1, 4), (2, 5), (3, 3), (8, 2), (5, 0)] {
            let t = TreeIndex::new(a, k).unwrap();
            let kids: Vec<usize> = (0..t.num_internal()).flat_map(|i| t.children(i)).collect();
            assert_eq!(
                kids,
                (1..t.num_nodes()).collect::<Vec<_>>(),
                "arity {a} depth {k}"
            );
            for l in 0..=k {
                assert_eq!(t.level_range(l).len(), a.pow(l as u32));
            }
            for i in 1..t.num_nodes() {
                let p = t.parent(i).unwrap();
                assert!(t.children(p).contains(&i));
                assert_eq!(t.level_of(i), t.level_of(p) + 1);
                assert_eq!(t.children(p).start + t.edge_action(i).unwrap(), i);
            }
        }
    }

    #[test]
    fn huge_trees_are_an_error() {
        assert_eq!(
            TreeIndex::new(1000, 40),
            Err(TreeError::TooLarge {
                arity: 1000,
                depth: 40
            })
        );
        assert_eq!(TreeIndex::new(0, 1), Err(TreeError::ZeroArity));
    }
}
