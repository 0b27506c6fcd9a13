//! Column colouring of a finite-difference Jacobian with known structure (Curtis, Powell &
//! Reid 1974): columns that reach disjoint sets of rows are perturbed in one evaluation, and
//! each row of the result is credited to the one perturbed column that reaches it.

/// The columns grouped into colours, and the rows each column can reach.
#[derive(Debug, Clone, PartialEq)]
pub struct Colouring {
    /// Columns perturbed together, per colour.
    colours: Vec<Vec<usize>>,
    /// Rows column `j` can reach, ascending.
    rows: Vec<Vec<usize>>,
}

impl Colouring {
    /// One colour per column, every row reachable: the dense Jacobian of `n` states.
    pub fn dense(n: usize) -> Self {
        Self {
            colours: (0..n).map(|j| vec![j]).collect(),
            rows: vec![(0..n).collect(); n],
        }
    }

    /// Colours for the structure `rows` (`rows[j]`: the rows of `∂f/∂y` that column `j` can
    /// reach) of an `n × n` Jacobian, greedily, the columns that reach the most rows first.
    /// An index outside `0..n` or a table of other than `n` columns is refused with the
    /// reason.
    pub fn new(n: usize, mut rows: Vec<Vec<usize>>) -> Result<Self, String> {
        if rows.len() != n {
            return Err(format!(
                "{} columns of structure for {n} states",
                rows.len()
            ));
        }
        for (j, r) in rows.iter_mut().enumerate() {
            if let Some(i) = r.iter().find(|&&i| i >= n) {
                return Err(format!("column {j} reaches row {i} of only {n}"));
            }
            r.sort_unstable();
            r.dedup();
        }
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&j| std::cmp::Reverse(rows[j].len()));
        let mut colours: Vec<(Vec<usize>, Vec<bool>)> = Vec::new();
        for j in order {
            let fits = |taken: &Vec<bool>| rows[j].iter().all(|&i| !taken[i]);
            let c = match colours.iter().position(|(_, taken)| fits(taken)) {
                Some(c) => c,
                None => {
                    colours.push((Vec::new(), vec![false; n]));
                    colours.len() - 1
                }
            };
            colours[c].0.push(j);
            for &i in &rows[j] {
                colours[c].1[i] = true;
            }
        }
        Ok(Self {
            colours: colours.into_iter().map(|(c, _)| c).collect(),
            rows,
        })
    }

    /// The colours: the columns perturbed in each evaluation.
    pub fn colours(&self) -> &[Vec<usize>] {
        &self.colours
    }

    /// The rows column `j` can reach.
    pub fn rows(&self, j: usize) -> &[usize] {
        &self.rows[j]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tridiagonal_matrix_takes_three_colours() {
        // Column j of a tridiagonal matrix reaches rows j−1, j, j+1: columns three apart
        // share a colour.
        let n = 10;
        let rows = (0..n)
            .map(|j: usize| (j.saturating_sub(1)..(j + 2).min(n)).collect())
            .collect();
        let c = Colouring::new(n, rows).unwrap();
        assert_eq!(c.colours().len(), 3);
        for colour in c.colours() {
            for (a, &j) in colour.iter().enumerate() {
                for &k in &colour[a + 1..] {
                    assert!(c.rows(j).iter().all(|i| !c.rows(k).contains(i)), "{j} {k}");
                }
            }
        }
        let mut all: Vec<usize> = c.colours().concat();
        all.sort_unstable();
        assert_eq!(all, (0..n).collect::<Vec<_>>());
    }

    #[test]
    fn a_full_column_and_bad_indices() {
        assert_eq!(Colouring::dense(4).colours().len(), 4);
        let full = vec![vec![0, 1, 2]; 3];
        assert_eq!(Colouring::new(3, full).unwrap().colours().len(), 3);
        let e = Colouring::new(2, vec![vec![0], vec![2]]).unwrap_err();
        assert!(e.contains("column 1 reaches row 2"), "{e}");
        assert!(Colouring::new(3, vec![vec![0]]).is_err());
    }
}
