package org.visitortracker.core.track.internal;

import java.util.ArrayList;
import java.util.List;

/**
 * Minimum-cost one-to-one matching where some pairs are forbidden (outside a gate).
 * Forbidden pairs get a cost larger than any sum of allowed ones, so the exact solver never trades
 * an allowed match for a forbidden one; pairs that still land on a forbidden cell are dropped.
 */
public final class GatedAssignment {
    private GatedAssignment() {}

    /** A matched pair (row, col) and its cost. */
    public record Pair(int row, int col, double cost) {}

    /** @param cost NaN (or infinite) marks a forbidden pair */
    public static List<Pair> solve(double[][] cost) {
        int rows = cost.length;
        List<Pair> out = new ArrayList<>();
        if (rows == 0 || cost[0].length == 0) return out;
        int cols = cost[0].length;
        double maxAllowed = 0;
        boolean any = false;
        for (double[] r : cost) for (double c : r) if (Double.isFinite(c)) { maxAllowed = Math.max(maxAllowed, Math.abs(c)); any = true; }
        if (!any) return out;
        double forbidden = (maxAllowed + 1) * (Math.min(rows, cols) + 1) * 2;
        double[][] filled = new double[rows][cols];
        for (int i = 0; i < rows; i++) for (int j = 0; j < cols; j++) {
            filled[i][j] = Double.isFinite(cost[i][j]) ? cost[i][j] : forbidden;
        }
        int[] assign = HungarianSolver.solve(filled);
        for (int i = 0; i < rows; i++) {
            int j = assign[i];
            if (j >= 0 && Double.isFinite(cost[i][j])) out.add(new Pair(i, j, cost[i][j]));
        }
        return out;
    }
}
