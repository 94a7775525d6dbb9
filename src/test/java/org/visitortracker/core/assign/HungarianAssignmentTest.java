package org.visitortracker.core.assign;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

class HungarianAssignmentTest {
    private static final double N = Double.NaN;
    private static final double INF = Double.POSITIVE_INFINITY;

    @Test
    void solvesSmallSquareProblem() {
        double[][] c = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
        int[] a = HungarianAssignment.solve(c);
        assertArrayEquals(new int[]{1, 0, 2}, a);
        assertEquals(5, HungarianAssignment.totalCost(c, a), 0);
    }

    /**
     * Ties broken as scipy.optimize.linear_sum_assignment (SciPy 1.17.1) breaks them; expected values from
     * {@code r, c = linear_sum_assignment(np.array(m, float))}.
     */
    @Test
    void breaksTiesLikeScipy() {
        assertArrayEquals(new int[]{0, 1}, HungarianAssignment.solve(new double[][]{{1, 1}, {1, 1}}));
        assertArrayEquals(new int[]{0, 1, 2}, HungarianAssignment.solve(new double[3][3]));
        assertArrayEquals(new int[]{0, 1}, HungarianAssignment.solve(new double[2][3]));
        assertArrayEquals(new int[]{0, 1, -1}, HungarianAssignment.solve(new double[3][2]));
        assertArrayEquals(new int[]{0, 1, 2},
                HungarianAssignment.solve(new double[][]{{1, 2, 1, 2}, {2, 1, 2, 1}, {1, 1, 1, 1}}));
        assertArrayEquals(new int[]{0, 1, 2, -1},
                HungarianAssignment.solve(new double[][]{{1, 2, 1}, {2, 1, 2}, {1, 1, 1}, {2, 2, 1}}));
    }

    /**
     * Forbidden pairs as py-motmetrics' scipy path ({@code motmetrics.lap.lsa_solve_scipy}, which adds expensive
     * edges, solves and drops them) returns them.
     */
    @Test
    void forbiddenPairsAsMotmetrics() {
        assertArrayEquals(new int[]{0, -1, 1}, HungarianAssignment.solve(new double[][]{{0.1, N, 0.4}, {N, N, N}, {0.3, 0.2, N}}));
        // more pairs beat a cheaper single pair: 0.4 + 0.1 rather than 0.0 alone
        assertArrayEquals(new int[]{1, 0}, HungarianAssignment.solve(new double[][]{{0.0, 0.4}, {0.1, INF}}));
        assertArrayEquals(new int[]{-1, 0, 1, -1},
                HungarianAssignment.solve(new double[][]{{N, 0.3}, {0.2, N}, {0.25, 0.25}, {N, N}}));
        assertArrayEquals(new int[]{-1, -1}, HungarianAssignment.solve(new double[][]{{N, INF}, {INF, N}}));
    }

    @Test
    void emptyAndInvalidInput() {
        assertArrayEquals(new int[0], HungarianAssignment.solve(new double[0][0]));
        assertArrayEquals(new int[]{-1, -1}, HungarianAssignment.solve(new double[2][0]));
        assertThrows(IllegalArgumentException.class, () -> HungarianAssignment.solve(new double[][]{{1, 2}, {3}}));
        assertThrows(IllegalArgumentException.class,
                () -> HungarianAssignment.solve(new double[][]{{Double.NEGATIVE_INFINITY}}));
    }

    /** Against exhaustive search: most allowed pairs first, then least cost (rectangular, with forbidden pairs). */
    @Test
    void matchesBruteForceOnRandomMatrices() {
        Random rnd = new Random(42);
        for (int trial = 0; trial < 400; trial++) {
            int nr = 1 + rnd.nextInt(5), nc = 1 + rnd.nextInt(5);
            double[][] c = new double[nr][nc];
            for (int i = 0; i < nr; i++) {
                for (int j = 0; j < nc; j++) {
                    double u = rnd.nextDouble();
                    c[i][j] = u < 0.25 ? (rnd.nextBoolean() ? N : INF) : (trial % 3 == 0 ? rnd.nextInt(3) : rnd.nextDouble() * 10 - 3);
                }
            }
            int[] a = HungarianAssignment.solve(c);
            boolean[] used = new boolean[nc];
            int pairs = 0;
            for (int i = 0; i < nr; i++) {
                if (a[i] < 0) continue;
                assertEquals(false, used[a[i]], "column used twice");
                used[a[i]] = true;
                assertEquals(true, Double.isFinite(c[i][a[i]]), "forbidden pair returned");
                pairs++;
            }
            double[] best = best(c, 0, new boolean[nc], 0, 0);
            assertEquals(best[0], pairs, "pairs in trial " + trial);
            assertEquals(best[1], HungarianAssignment.totalCost(c, a), 1e-9, "cost in trial " + trial);
        }
    }

    /** {max pairs, min cost among those} over rows r.. by exhaustive search. */
    private static double[] best(double[][] c, int r, boolean[] used, int pairs, double cost) {
        if (r == c.length) return new double[]{pairs, cost};
        double[] b = best(c, r + 1, used, pairs, cost);
        for (int j = 0; j < used.length; j++) {
            if (used[j] || !Double.isFinite(c[r][j])) continue;
            used[j] = true;
            double[] o = best(c, r + 1, used, pairs + 1, cost + c[r][j]);
            used[j] = false;
            if (o[0] > b[0] || (o[0] == b[0] && o[1] < b[1])) b = o;
        }
        return b;
    }
}
