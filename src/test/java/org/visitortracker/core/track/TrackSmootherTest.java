package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class TrackSmootherTest {
    private static BoundingBox walk(int f) {
        return new BoundingBox(100 + 4 * f, 50 + 0.5 * f, 40 + 0.1 * f, 100 + 0.25 * f);
    }

    @Test
    void aStraightWalkIsLeftAsItIsEvenAtTheEndsOfTheRun() {
        List<TrackedObject> rows = new ArrayList<>();
        for (int f = 1; f <= 30; f++) rows.add(new TrackedObject(f, 7, walk(f), 0.9));
        List<TrackedObject> out = TrackSmoother.smooth(rows, 3);
        assertEquals(rows.size(), out.size());
        for (TrackedObject o : out) {
            BoundingBox e = walk(o.frame());
            assertEquals(e.x(), o.box().x(), 1e-9);
            assertEquals(e.y(), o.box().y(), 1e-9);
            assertEquals(e.width(), o.box().width(), 1e-9);
            assertEquals(e.height(), o.box().height(), 1e-9);
            assertEquals(0.9, o.confidence());
        }
    }

    @Test
    void noisyBoxesComeCloserToTheWalk() {
        Random rnd = new Random(42);
        List<TrackedObject> rows = new ArrayList<>();
        for (int f = 1; f <= 60; f++) {
            BoundingBox b = walk(f);
            rows.add(new TrackedObject(f, 1, new BoundingBox(b.x() + 3 * rnd.nextGaussian(), b.y() + 3 * rnd.nextGaussian(),
                    b.width(), b.height() + 3 * rnd.nextGaussian()), 1));
        }
        double before = 0, after = 0;
        for (TrackedObject o : rows) before += 1 - walk(o.frame()).iou(o.box());
        for (TrackedObject o : TrackSmoother.smooth(rows, 3)) after += 1 - walk(o.frame()).iou(o.box());
        assertTrue(after < 0.6 * before, before + " -> " + after);
    }

    @Test
    void runsSeparatedByAGapAndDifferentIdsAreSmoothedApart() {
        List<TrackedObject> rows = new ArrayList<>();
        // id 1 stands at x 0 up to frame 10 and at x 500 from frame 13 (a gap of two frames): no blending across it
        for (int f = 1; f <= 10; f++) rows.add(new TrackedObject(f, 1, new BoundingBox(0, 0, 10, 20), 1));
        for (int f = 13; f <= 20; f++) rows.add(new TrackedObject(f, 1, new BoundingBox(500, 0, 10, 20), 1));
        for (int f = 1; f <= 20; f++) rows.add(new TrackedObject(f, 2, new BoundingBox(900, 0, 10, 20), 1));
        List<TrackedObject> out = TrackSmoother.smooth(rows, 5);
        for (TrackedObject o : out) {
            double expected = o.visitorId() == 2 ? 900 : o.frame() <= 10 ? 0 : 500;
            assertEquals(expected, o.box().x(), 1e-9, o.toString());
        }
        for (int i = 1; i < out.size(); i++) {
            TrackedObject a = out.get(i - 1), b = out.get(i);
            assertTrue(a.frame() < b.frame() || a.frame() == b.frame() && a.visitorId() < b.visitorId(), "sorted by frame, then id");
        }
    }

    @Test
    void fillAndSmoothFillsOnlyGapsUpToTheLimit() {
        List<TrackedObject> rows = new ArrayList<>();
        for (int f = 1; f <= 10; f++) if (f != 5 && f != 6) rows.add(new TrackedObject(f, 1, walk(f), 1));
        for (int f = 20; f <= 25; f++) rows.add(new TrackedObject(f, 1, walk(f), 1));
        List<TrackedObject> out = TrackSmoother.fillAndSmooth(rows, 2, 2);
        assertEquals(rows.size() + 2, out.size(), "frames 5 and 6 filled, 11-19 (9 frames) not");
        for (TrackedObject o : out) assertEquals(walk(o.frame()).x(), o.box().x(), 1e-9);
        assertEquals(rows, TrackSmoother.smooth(rows, 0), "sigma 0 changes nothing");
        assertThrows(IllegalArgumentException.class, () -> TrackSmoother.smooth(rows, -1));
    }
}
