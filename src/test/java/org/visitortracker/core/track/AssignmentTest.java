package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.core.track.internal.GatedAssignment;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class AssignmentTest {

    // The solver itself (exactness, SciPy ties, degenerate input) is tested in core.assign.HungarianAssignmentTest.

    @Test
    void gatedAssignmentOfNothingAllowedIsEmpty() {
        double N = Double.NaN, I = Double.POSITIVE_INFINITY;
        assertTrue(GatedAssignment.solve(new double[0][0]).isEmpty());
        assertTrue(GatedAssignment.solve(new double[2][0]).isEmpty());
        assertTrue(GatedAssignment.solve(new double[][]{{N, I}, {I, N}}).isEmpty());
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
