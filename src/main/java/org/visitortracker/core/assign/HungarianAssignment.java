package org.visitortracker.core.assign;

import java.util.Arrays;

/**
 * Exact minimum-cost rectangular assignment (the linear sum assignment problem).
 *
 * <p>Algorithm: the shortest augmenting path method of Jonker &amp; Volgenant (1987) in the rectangular form
 * described by D. F. Crouse, "On implementing 2D rectangular assignment algorithms", IEEE TAES 52(4), 2016.
 * It is the algorithm of SciPy's {@code scipy.optimize.linear_sum_assignment} (since SciPy 1.4), followed step
 * for step, including its tie-breaking (free columns win ties, columns are scanned from the last one, the matrix
 * is transposed when it has more rows than columns), so that on ties it picks the same assignment as SciPy.
 * That matters for metric parity with TrackEval, which calls SciPy.
 *
 * <p>Forbidden pairs ({@link Double#POSITIVE_INFINITY} or NaN) are never returned. A forbidden pair is first
 * given the finite cost {@code 2·r·c + 1}, with {@code r = min(rows, cols)} and {@code c = 1 + max |finite
 * cost|}: then any assignment with fewer forbidden pairs is cheaper, so the result is an assignment with the
 * largest possible number of allowed pairs and, among those, the least total cost. This is the construction
 * py-motmetrics uses ({@code motmetrics.lap.add_expensive_edges}) before calling SciPy or lap, which is what
 * per-frame CLEAR MOT matching needs: distances are non-negative, so a plain "minimum cost with optional
 * pairs" would match nothing. Rows left without an allowed pair get -1.
 *
 * <p>Complexity O(r²·max(rows, cols)); fine for per-frame matrices and for identity matching of a few hundred
 * tracks.
 */
public final class HungarianAssignment {
    private HungarianAssignment() {}

    /**
     * Minimum-cost assignment of rows to columns.
     *
     * @param cost rectangular matrix, {@code cost[row][col]}; +Inf or NaN marks a forbidden pair
     * @return for each row the assigned column, or -1 if the row is unassigned
     * @throws IllegalArgumentException for a ragged matrix or a -Inf entry
     */
    public static int[] solve(double[][] cost) {
        int nr = cost.length;
        int[] result = new int[nr];
        Arrays.fill(result, -1);
        if (nr == 0) return result;
        int nc = cost[0].length;
        double maxAbs = -1;
        for (double[] row : cost) {
            if (row.length != nc) throw new IllegalArgumentException("cost matrix rows differ in length");
            for (double x : row) {
                if (x == Double.NEGATIVE_INFINITY) throw new IllegalArgumentException("cost -Infinity is not allowed");
                if (Double.isFinite(x)) maxAbs = Math.max(maxAbs, Math.abs(x));
            }
        }
        if (nc == 0 || maxAbs < 0) return result; // nothing assignable
        double forbidden = 2.0 * Math.min(nr, nc) * (maxAbs + 1) + 1;

        boolean transpose = nc < nr;
        int rows = transpose ? nc : nr;
        int cols = transpose ? nr : nc;
        double[] c = new double[rows * cols];
        for (int i = 0; i < nr; i++) {
            for (int j = 0; j < nc; j++) {
                double x = cost[i][j];
                double v = Double.isFinite(x) ? x : forbidden;
                if (transpose) c[j * cols + i] = v; else c[i * cols + j] = v;
            }
        }
        int[] col4row = solveSquareOrWide(c, rows, cols);
        for (int i = 0; i < rows; i++) {
            int r = transpose ? col4row[i] : i;
            int k = transpose ? i : col4row[i];
            if (Double.isFinite(cost[r][k])) result[r] = k;
        }
        return result;
    }

    /** Crouse's shortest augmenting path for rows <= cols; c is row-major; returns the column of each row. */
    private static int[] solveSquareOrWide(double[] c, int nr, int nc) {
        double[] u = new double[nr];
        double[] v = new double[nc];
        double[] shortest = new double[nc];
        int[] path = new int[nc];
        int[] col4row = new int[nr];
        int[] row4col = new int[nc];
        boolean[] sr = new boolean[nr];
        boolean[] sc = new boolean[nc];
        int[] remaining = new int[nc];
        Arrays.fill(path, -1);
        Arrays.fill(col4row, -1);
        Arrays.fill(row4col, -1);

        for (int curRow = 0; curRow < nr; curRow++) {
            // Dijkstra-like search for the cheapest augmenting path from curRow to a free column.
            double minVal = 0;
            int numRemaining = nc;
            for (int it = 0; it < nc; it++) remaining[it] = nc - it - 1;
            Arrays.fill(sr, false);
            Arrays.fill(sc, false);
            Arrays.fill(shortest, Double.POSITIVE_INFINITY);
            int sink = -1;
            int i = curRow;
            while (sink == -1) {
                int index = -1;
                double lowest = Double.POSITIVE_INFINITY;
                sr[i] = true;
                for (int it = 0; it < numRemaining; it++) {
                    int j = remaining[it];
                    double r = minVal + c[i * nc + j] - u[i] - v[j];
                    if (r < shortest[j]) {
                        path[j] = i;
                        shortest[j] = r;
                    }
                    if (shortest[j] < lowest || (shortest[j] == lowest && row4col[j] == -1)) {
                        lowest = shortest[j];
                        index = it;
                    }
                }
                minVal = lowest;
                if (index < 0 || minVal == Double.POSITIVE_INFINITY) {
                    throw new IllegalStateException("assignment infeasible"); // cannot happen: all costs are finite
                }
                int j = remaining[index];
                if (row4col[j] == -1) sink = j; else i = row4col[j];
                sc[j] = true;
                remaining[index] = remaining[--numRemaining];
            }
            // Dual update keeps reduced costs non-negative.
            u[curRow] += minVal;
            for (int r = 0; r < nr; r++) {
                if (sr[r] && r != curRow) u[r] += minVal - shortest[col4row[r]];
            }
            for (int j = 0; j < nc; j++) {
                if (sc[j]) v[j] -= minVal - shortest[j];
            }
            // Augment along the path back to curRow.
            int j = sink;
            while (true) {
                int r = path[j];
                row4col[j] = r;
                int tmp = col4row[r];
                col4row[r] = j;
                j = tmp;
                if (r == curRow) break;
            }
        }
        return col4row;
    }

    /** Total cost of an assignment returned by {@link #solve}, over assigned rows only. */
    public static double totalCost(double[][] cost, int[] assignment) {
        double s = 0;
        for (int i = 0; i < assignment.length; i++) if (assignment[i] >= 0) s += cost[i][assignment[i]];
        return s;
    }
}
