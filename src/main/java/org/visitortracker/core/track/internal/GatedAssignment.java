package org.visitortracker.core.track.internal;

import org.visitortracker.core.assign.HungarianAssignment;

import java.util.ArrayList;
import java.util.List;

/**
 * Minimum-cost one-to-one matching where some pairs are forbidden (outside a gate), as (row, col, cost)
 * pairs. The solver is {@link HungarianAssignment} (the project's one exact, SciPy-equivalent solver): it
 * gives forbidden pairs a cost larger than any sum of allowed ones, so it never trades an allowed match
 * for a forbidden one, i.e. it finds the most allowed pairs and, among those, the cheapest.
 */
public final class GatedAssignment {
    private GatedAssignment() {}

    /** A matched pair (row, col) and its cost. */
    public record Pair(int row, int col, double cost) {}

    /** @param cost NaN (or +infinite) marks a forbidden pair */
    public static List<Pair> solve(double[][] cost) {
        List<Pair> out = new ArrayList<>();
        int[] assign = HungarianAssignment.solve(cost);
        for (int i = 0; i < assign.length; i++) {
            if (assign[i] >= 0) out.add(new Pair(i, assign[i], cost[i][assign[i]]));
        }
        return out;
    }
}
