package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

class MotionAppearanceSearchTest {
    private static final double FPS = 10;

    private static TrackerConfig cfg(String... kv) {
        Settings s = Settings.empty();
        for (int i = 0; i < kv.length; i += 2) s = s.with(kv[i], kv[i + 1]);
        return TrackerConfig.from(s);
    }

    /** Mass split between two bins: a and 1 - a. */
    private static ColorHistogram twoBins(int i, int j, float a) {
        float[] b = new float[16];
        b[i] = a;
        b[j] = 1 - a;
        return new ColorHistogram(b);
    }

    private static LostVisitor lost(ColorHistogram model) {
        return new LostVisitor(7, new BoundingBox(100, 100, 40, 100), 2, 0, 10, model, List.of());
    }

    @Test
    void aCandidateInsideTheMotionGateMustStillLookLikeTheVisitor() {
        ColorHistogram visitor = twoBins(0, 1, 0.7f), similar = twoBins(0, 1, 0.6f), other = twoBins(2, 3, 0.7f);
        BoundingBox expected = new BoundingBox(110, 100, 40, 100); // 5 frames on at 2 px a frame
        MotionAppearanceSearch gated = new MotionAppearanceSearch(cfg(), FPS);
        assertEquals(TrackerConfig.AppearanceMeasure.BHATTACHARYYA, cfg().appearanceMeasure());
        assertTrue(similar.bhattacharyya(visitor) >= cfg().searchMinSimilarity());
        assertTrue(other.bhattacharyya(visitor) < cfg().searchMinSimilarity());
        assertFalse(Double.isNaN(gated.cost(lost(visitor), 15, expected, similar)));
        assertTrue(Double.isNaN(gated.cost(lost(visitor), 15, expected, other)), "someone else at the expected place");
        assertFalse(Double.isNaN(gated.cost(lost(visitor), 15, expected, null)), "no histogram: motion alone decides");
        assertFalse(Double.isNaN(gated.cost(lost(null), 15, expected, other)), "no model: motion alone decides");

        MotionAppearanceSearch open = new MotionAppearanceSearch(cfg("tracker.search-min-similarity", "-1"), FPS);
        assertFalse(Double.isNaN(open.cost(lost(visitor), 15, expected, other)), "-1 switches the gate off");
    }

    @Test
    void aCandidateAtTheEdgeOfBothGatesIsNotTaken() {
        ColorHistogram visitor = twoBins(0, 1, 0.9f), barely = twoBins(0, 1, 0.1f), same = twoBins(0, 1, 0.85f);
        double barelySim = barely.bhattacharyya(visitor);
        assertTrue(barelySim >= cfg().searchMinSimilarity() && barelySim < 0.65, "passes the appearance gate, but only just: " + barelySim);
        assertTrue(same.bhattacharyya(visitor) > 0.95);
        // Expected centre at frame 15: (130, 150); gate radius 100 * (1.0 + 0.1 * 0.5 s) = 105 px.
        BoundingBox atExpected = new BoundingBox(110, 100, 40, 100);
        BoundingBox nearEdge = new BoundingBox(110 + 100, 100, 40, 100); // 0.95 of the radius away
        MotionAppearanceSearch search = new MotionAppearanceSearch(cfg(), FPS);
        assertEquals(1.5, cfg().searchJointGate());

        assertTrue(Double.isNaN(search.cost(lost(visitor), 15, nearEdge, barely)), "far off and barely similar");
        assertFalse(Double.isNaN(search.cost(lost(visitor), 15, nearEdge, same)), "far off, but the same colours");
        assertFalse(Double.isNaN(search.cost(lost(visitor), 15, atExpected, barely)), "barely similar, but where expected");
        assertFalse(Double.isNaN(search.cost(lost(visitor), 15, nearEdge, null)), "no histogram: motion alone decides");

        MotionAppearanceSearch square = new MotionAppearanceSearch(cfg("tracker.search-joint-gate", "2"), FPS);
        assertFalse(Double.isNaN(square.cost(lost(visitor), 15, nearEdge, barely)), "2: only the two gates");
    }

    @Test
    void theMeasureIsConfigurable() {
        ColorHistogram a = twoBins(0, 1, 0.7f), b = twoBins(0, 1, 0.6f);
        assertEquals(a.bhattacharyya(b), cfg().similarity(a, b), 1e-12);
        assertEquals(a.correlation(b), cfg("tracker.appearance-measure", "correlation").similarity(a, b), 1e-12);
    }

    @Test
    void aYoungTrackGoesOnlyToAVisitorLostBeforeItStarted() {
        ColorHistogram visitor = twoBins(0, 1, 0.7f);
        BoundingBox expected = new BoundingBox(110, 100, 40, 100);
        org.visitortracker.core.model.Detection d = new org.visitortracker.core.model.Detection(15, expected, 0.95);
        // lost() was last seen at frame 10
        for (int start : new int[] {9, 10, 11}) {
            MotionAppearanceSearch search = new MotionAppearanceSearch(cfg(), FPS);
            search.onLost(lost(visitor));
            List<Recovery> r = search.search(15, List.of(new AssociationStep.UnmatchedDetection(0, d, visitor, start)));
            assertEquals(start > 10 ? 1 : 0, r.size(), "young track started at " + start);
        }
        MotionAppearanceSearch search = new MotionAppearanceSearch(cfg(), FPS);
        search.onLost(lost(visitor));
        assertEquals(1, search.search(15, List.of(new AssociationStep.UnmatchedDetection(0, d, visitor))).size(),
                "a free detection has no start constraint");
    }
}
