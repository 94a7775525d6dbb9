package org.visitortracker.core.track;

import org.visitortracker.core.track.internal.GreedyMatcher;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;

/**
 * Lost-visitor search of {@link PaperTracker}: the paper's rule applied to visitors not seen lately:
 * a detection whose HSV histogram correlates with a stored visitor's at least
 * {@code similarity-threshold} is that visitor (best first, one to one). No motion, no time limit:
 * the paper keeps every visitor it has seen. Without histograms it finds nobody.
 */
public final class HistogramSearch extends LostVisitorStore {
    private final double threshold;

    public HistogramSearch(double similarityThreshold) {
        this.threshold = similarityThreshold;
    }

    @Override
    public List<Recovery> search(int frame, List<AssociationStep.UnmatchedDetection> unmatched) {
        List<LostVisitor> rows = new ArrayList<>(lost.values());
        List<GreedyMatcher.Candidate> cands = new ArrayList<>();
        for (int i = 0; i < rows.size(); i++) {
            LostVisitor v = rows.get(i);
            if (v.model() == null || v.lastFrame() >= frame) continue;
            for (int j = 0; j < unmatched.size(); j++) {
                AssociationStep.UnmatchedDetection u = unmatched.get(j);
                if (u.appearance() == null) continue;
                double sim = u.appearance().correlation(v.model());
                if (sim >= threshold) cands.add(new GreedyMatcher.Candidate(i, j, sim));
            }
        }
        List<Recovery> out = new ArrayList<>();
        for (GreedyMatcher.Candidate c : GreedyMatcher.match(cands, new HashSet<>(), new HashSet<>())) {
            LostVisitor v = rows.get(c.row());
            out.add(new Recovery(v.id(), unmatched.get(c.col()).index(), 1 - c.score()));
            lost.remove(v.id());
        }
        return out;
    }
}
