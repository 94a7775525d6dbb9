package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.core.track.internal.GatedAssignment;
import org.visitortracker.core.track.internal.HungarianSolver;

import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class AssignmentTest {

    @Test
    void solvesAKnownSquareProblem() {
        double[][] c = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
        assertArrayEquals(new int[]{1, 0, 2}, HungarianSolver.solve(c));
    }

    @Test
    void matchesBruteForceOnRandomRectangularMatrices() {
        Random rnd = new Random(42);
        for (int trial = 0; trial < 300; trial++) {
            int n = 1 + rnd.nextInt(6), m = 1 + rnd.nextInt(6);
            double[][] c = new double[n][m];
            for (double[] r : c) for (int j = 0; j < m; j++) r[j] = rnd.nextInt(20) - 5;
            int[] a = HungarianSolver.solve(c);
            double got = 0;
            Set<Integer> cols = new HashSet<>();
            int assigned = 0;
            for (int i = 0; i < n; i++) {
                if (a[i] >= 0) { got += c[i][a[i]]; assigned++; assertTrue(cols.add(a[i]), "column used twice"); }
            }
            assertEquals(Math.min(n, m), assigned);
            assertEquals(brute(c, 0, new boolean[m], Math.min(n, m)), got, 1e-9, "trial " + trial);
        }
    }

    /** Minimum over assignments of min(n,m) pairs, rows or columns left out when the matrix is not square. */
    private static double brute(double[][] c, int row, boolean[] used, int need) {
        int n = c.length, m = c[0].length;
        if (need == 0) return 0;
        if (n - row < need) return Double.POSITIVE_INFINITY;
        double best = brute(c, row + 1, used, need); // skip this row (only possible when n > m)
        for (int j = 0; j < m; j++) {
            if (used[j]) continue;
            used[j] = true;
            best = Math.min(best, c[row][j] + brute(c, row + 1, used, need - 1));
            used[j] = false;
        }
        return best;
    }

    @Test
    void emptyAndDegenerateInputs() {
        assertEquals(0, HungarianSolver.solve(new double[0][0]).length);
        assertArrayEquals(new int[]{-1, -1}, HungarianSolver.solve(new double[2][0]));
        assertThrows(IllegalArgumentException.class, () -> HungarianSolver.solve(new double[][]{{1, Double.NaN}}));
    }

    @Test
    void gatedAssignmentNeverReturnsAForbiddenPair() {
        double N = Double.NaN;
        double[][] c = {{0.1, N, N}, {0.2, N, N}, {N, N, 0.5}};
        List<GatedAssignment.Pair> pairs = GatedAssignment.solve(c);
        assertEquals(2, pairs.size());
        assertEquals(new GatedAssignment.Pair(0, 0, 0.1), pairs.get(0));
        assertEquals(new GatedAssignment.Pair(2, 2, 0.5), pairs.get(1));
    }

    @Test
    void gatedAssignmentPrefersMoreMatchesOverCheaperFewer() {
        // Row 0 alone would take column 0 (cost 0); the best complete matching gives both rows a column.
        double N = Double.NaN;
        double[][] c = {{0, 0.9}, {0.5, N}};
        List<GatedAssignment.Pair> pairs = GatedAssignment.solve(c);
        assertEquals(List.of(new GatedAssignment.Pair(0, 1, 0.9), new GatedAssignment.Pair(1, 0, 0.5)), pairs);
    }
}
