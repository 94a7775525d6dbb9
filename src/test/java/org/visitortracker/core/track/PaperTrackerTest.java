package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class PaperTrackerTest extends MultiObjectTrackerContractTest {

    @Override
    MultiObjectTracker create(TrackerConfig cfg, LostVisitorSearch search) {
        return new PaperTracker(cfg, search);
    }

    @Override
    LostVisitorSearch newSearch(TrackerConfig cfg) {
        return new HistogramSearch(cfg.similarityThreshold());
    }

    private static ColorHistogram peak(int bin) {
        float[] b = new float[8];
        b[bin] = 1;
        b[(bin + 1) % 8] = 0.3f;
        return new ColorHistogram(b);
    }

    private static Detection det(int f, double x) {
        return new Detection(f, new BoundingBox(x, 0, 20, 50), 1);
    }

    @Test
    void theSameHistogramIsTheSameVisitorWhereverItIs() {
        MultiObjectTracker t = create();
        TrackerUpdate a = t.update(1, List.of(det(1, 0)), List.of(peak(2)));
        TrackerUpdate b = t.update(2, List.of(det(2, 600)), List.of(peak(2)));
        assertEquals(List.of(1), a.born());
        assertEquals(1, b.tracked().get(0).visitorId());
        assertEquals(List.of(), b.born());
    }

    @Test
    void belowTheThresholdIsANewVisitor() {
        MultiObjectTracker t = create();
        t.update(1, List.of(det(1, 0)), List.of(peak(2)));
        TrackerUpdate b = t.update(2, List.of(det(2, 0)), List.of(peak(5)));
        assertEquals(List.of(2), b.born());
    }

    @Test
    void theThresholdIsConfigurable() {
        float[] h1 = {1, 0.5f, 0, 0, 0, 0, 0, 0}, h2 = {1, 0.2f, 0.3f, 0, 0, 0, 0, 0};
        double corr = new ColorHistogram(h1).correlation(new ColorHistogram(h2));
        assertTrue(corr > 0.8 && corr < 0.95, "test histograms correlate " + corr);
        for (double thr : new double[]{0.8, 0.95}) {
            TrackerConfig cfg = TrackerConfig.from(Settings.of(Map.of("tracker.similarity-threshold", Double.toString(thr))));
            MultiObjectTracker t = new PaperTracker(cfg);
            t.update(1, List.of(det(1, 0)), List.of(new ColorHistogram(h1)));
            TrackerUpdate b = t.update(2, List.of(det(2, 0)), List.of(new ColorHistogram(h2)));
            assertEquals(thr < corr ? List.of() : List.of(2), b.born(), "threshold " + thr);
        }
    }

    @Test
    void twoDetectionsNeverShareAVisitor() {
        MultiObjectTracker t = create();
        t.update(1, List.of(det(1, 0)), List.of(peak(2)));
        TrackerUpdate b = t.update(2, List.of(det(2, 0), det(2, 300)), List.of(peak(2), peak(2)));
        assertEquals(2, b.tracked().size());
        assertEquals(List.of(2), b.born());
    }

    @Test
    void withoutHistogramsItFallsBackToOverlapWithTheLastBox() {
        MultiObjectTracker t = create();
        List<TrackedObject> out = new ArrayList<>();
        for (int f = 1; f <= 10; f++) out.addAll(t.update(f, List.of(det(f, 2 * f)), null).tracked());
        assertEquals(Set.of(1), out.stream().map(TrackedObject::visitorId).collect(java.util.stream.Collectors.toSet()));
        TrackerUpdate jump = t.update(11, List.of(det(11, 400)), null);
        assertEquals(List.of(2), jump.born(), "no motion model and no histogram: a jump is a new visitor");
    }

    @Test
    void aReturningVisitorIsFoundByTheSearch() {
        SyntheticScene s = new SyntheticScene(9, 60)
                .walk(1, 3, 100, 100, 4, 0, 1, 20)
                .walk(1, 3, 500, 300, -4, 0, 41, 60)
                .build(1);
        List<TrackerUpdate> ups = new ArrayList<>();
        Map<Integer, Set<Integer>> ids = s.idsPerPerson(s.run(create(), true, ups));
        assertEquals(1, ids.get(1).size());
        assertTrue(ups.stream().anyMatch(u -> u.recovered().contains(ids.get(1).iterator().next())));
    }
}
