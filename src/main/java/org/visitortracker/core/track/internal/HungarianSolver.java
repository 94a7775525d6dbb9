package org.visitortracker.core.track.internal;

import java.util.Arrays;

/**
 * Exact minimum-cost assignment on a rectangular cost matrix: the Hungarian method (Kuhn 1955)
 * in its O(n^2 m) shortest-augmenting-path form with dual potentials (Jonker-Volgenant style).
 *
 * <p>Stand-in until {@code org.visitortracker.core.assign.HungarianAssignment} (written on another
 * branch) lands; the two are to be unified at merge.
 */
public final class HungarianSolver {
    private HungarianSolver() {}

    /**
     * @param cost rows x cols, finite values; every row of the smaller side is assigned
     * @return for each row the assigned column, or -1 when there are more rows than columns
     */
    public static int[] solve(double[][] cost) {
        int rows = cost.length;
        if (rows == 0) return new int[0];
        int cols = cost[0].length;
        if (cols == 0) {
            int[] none = new int[rows];
            Arrays.fill(none, -1);
            return none;
        }
        for (double[] r : cost) {
            if (r.length != cols) throw new IllegalArgumentException("ragged cost matrix");
            for (double c : r) if (!Double.isFinite(c)) throw new IllegalArgumentException("cost must be finite, got " + c);
        }
        if (rows <= cols) return solveWide(cost, rows, cols);
        double[][] t = new double[cols][rows];
        for (int i = 0; i < rows; i++) for (int j = 0; j < cols; j++) t[j][i] = cost[i][j];
        int[] colToRow = solveWide(t, cols, rows);
        int[] rowToCol = new int[rows];
        Arrays.fill(rowToCol, -1);
        for (int j = 0; j < cols; j++) rowToCol[colToRow[j]] = j;
        return rowToCol;
    }

    /** n <= m. 1-based internal arrays, index 0 is the virtual start column. */
    private static int[] solveWide(double[][] a, int n, int m) {
        double[] u = new double[n + 1], v = new double[m + 1];
        int[] p = new int[m + 1], way = new int[m + 1];
        for (int i = 1; i <= n; i++) {
            p[0] = i;
            int j0 = 0;
            double[] minv = new double[m + 1];
            Arrays.fill(minv, Double.POSITIVE_INFINITY);
            boolean[] used = new boolean[m + 1];
            do {
                used[j0] = true;
                int i0 = p[j0], j1 = 0;
                double delta = Double.POSITIVE_INFINITY;
                for (int j = 1; j <= m; j++) {
                    if (used[j]) continue;
                    double cur = a[i0 - 1][j - 1] - u[i0] - v[j];
                    if (cur < minv[j]) { minv[j] = cur; way[j] = j0; }
                    if (minv[j] < delta) { delta = minv[j]; j1 = j; }
                }
                for (int j = 0; j <= m; j++) {
                    if (used[j]) { u[p[j]] += delta; v[j] -= delta; } else { minv[j] -= delta; }
                }
                j0 = j1;
            } while (p[j0] != 0);
            do {
                int j1 = way[j0];
                p[j0] = p[j1];
                j0 = j1;
            } while (j0 != 0);
        }
        int[] rowToCol = new int[n];
        Arrays.fill(rowToCol, -1);
        for (int j = 1; j <= m; j++) if (p[j] != 0) rowToCol[p[j] - 1] = j - 1;
        return rowToCol;
    }
}
