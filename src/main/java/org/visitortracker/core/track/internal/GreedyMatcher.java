package org.visitortracker.core.track.internal;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/** One-to-one matching by descending score: the best remaining pair first. Ties keep input order. */
public final class GreedyMatcher {
    private GreedyMatcher() {}

    public record Candidate(int row, int col, double score) {}

    public static List<Candidate> match(List<Candidate> candidates, Set<Integer> takenRows, Set<Integer> takenCols) {
        List<Candidate> sorted = new ArrayList<>(candidates);
        sorted.sort(Comparator.comparingDouble(Candidate::score).reversed());
        Set<Integer> rows = new HashSet<>(takenRows), cols = new HashSet<>(takenCols);
        List<Candidate> out = new ArrayList<>();
        for (Candidate c : sorted) {
            if (rows.contains(c.row()) || cols.contains(c.col())) continue;
            rows.add(c.row());
            cols.add(c.col());
            out.add(c);
        }
        return out;
    }
}
