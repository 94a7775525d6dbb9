package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** What every {@link MultiObjectTracker} must do; run by each implementation. */
abstract class MultiObjectTrackerContractTest {
    static final double FPS = 10;

    abstract MultiObjectTracker create(TrackerConfig cfg, LostVisitorSearch search);

    abstract LostVisitorSearch newSearch(TrackerConfig cfg);

    MultiObjectTracker create() {
        TrackerConfig cfg = TrackerConfig.defaults();
        return create(cfg, newSearch(cfg));
    }

    /** Three people, one crossing two others, one hidden for a second and a half. */
    static SyntheticScene busyScene(long seed) {
        return new SyntheticScene(seed, 80)
                .walk(1, 0, 50, 100, 6, 0, 1, 80)
                .walk(2, 4, 550, 130, -6, 0, 1, 80)
                .walk(3, 8, 300, 300, 1, -1, 10, 70).hide(30, 44)
                .build(0.95);
    }

    @Test
    void aSingleWalkerKeepsOneId() {
        SyntheticScene s = new SyntheticScene(1, 50).walk(1, 3, 10, 10, 4, 1, 1, 50).build(0.99);
        for (boolean app : new boolean[]{true, false}) {
            List<TrackedObject> out = s.run(create(), app, null);
            assertEquals(Set.of(1), s.idsPerPerson(out).get(1), "appearances " + app);
            assertTrue(out.size() >= 45, "written " + out.size());
        }
    }

    @Test
    void twoPhasesWithASeparateSearchEqualUpdate() {
        for (boolean app : new boolean[]{true, false}) {
            SyntheticScene s = busyScene(11);
            List<TrackerUpdate> viaUpdate = new ArrayList<>();
            s.run(create(), app, viaUpdate);

            TrackerConfig cfg = TrackerConfig.defaults();
            LostVisitorSearch agent = newSearch(cfg);
            // The tracker's own search is never used: the "search agent" gets snapshots by message.
            MultiObjectTracker tracker = create(cfg, newSearch(cfg));
            for (int f = 1; f <= s.frames; f++) {
                AssociationStep step = tracker.associate(f, s.detections.get(f), app ? s.appearances.get(f) : null);
                for (LostVisitor v : step.newlyLost()) agent.onLost(v);
                List<Recovery> rec = agent.search(f, step.unmatched());
                TrackerUpdate u = tracker.complete(step, rec);
                for (int id : u.departed()) agent.forget(id);
                assertEquals(viaUpdate.get(f - 1), u, "frame " + f + " appearances " + app);
            }
            assertTrue(tracker.search().lostIds().isEmpty(), "own search untouched");
        }
    }

    @Test
    void idsArePositiveAndEventsAreConsistent() {
        SyntheticScene s = busyScene(5);
        List<TrackerUpdate> ups = new ArrayList<>();
        s.run(create(), true, ups);
        Set<Integer> born = new HashSet<>();
        for (TrackerUpdate u : ups) {
            for (int id : u.born()) assertTrue(born.add(id), "born twice: " + id);
            for (TrackedObject t : u.tracked()) {
                assertEquals(u.frame(), t.frame());
                assertTrue(t.visitorId() >= 1);
                assertTrue(born.contains(t.visitorId()), "written before born: " + t);
            }
            for (int id : u.recovered()) assertTrue(u.tracked().stream().anyMatch(t -> t.visitorId() == id));
            Set<Integer> ids = new HashSet<>();
            for (TrackedObject t : u.tracked()) assertTrue(ids.add(t.visitorId()), "id twice in frame " + u.frame());
        }
    }

    @Test
    void framesMustIncrease() {
        MultiObjectTracker t = create();
        t.update(5, List.of(), null);
        assertThrows(IllegalArgumentException.class, () -> t.update(5, List.of(), null));
    }

    @Test
    void completeNeedsTheStepOfTheLastAssociate() {
        MultiObjectTracker t = create();
        AssociationStep step = t.associate(1, List.of(), null);
        assertThrows(IllegalStateException.class, () -> t.associate(2, List.of(), null));
        t.complete(step, List.of());
        assertThrows(IllegalStateException.class, () -> t.complete(step, List.of()));
    }

    @Test
    void appearancesMustMatchDetections() {
        Detection d = new Detection(1, new BoundingBox(0, 0, 10, 20), 1);
        assertThrows(IllegalArgumentException.class, () -> create().update(1, List.of(d), List.of()));
    }

    @Test
    void aNullHistogramEntryIsAccepted() {
        Detection d = new Detection(1, new BoundingBox(0, 0, 10, 20), 1);
        List<ColorHistogram> apps = new ArrayList<>();
        apps.add(null);
        MultiObjectTracker t = create();
        for (int f = 1; f <= 5; f++) t.update(f, List.of(new Detection(f, d.box(), 1)), apps);
    }

    @Test
    void aRecoveryMustNameAnUnmatchedDetection() {
        MultiObjectTracker t = create();
        AssociationStep step = t.associate(1, List.of(new Detection(1, new BoundingBox(0, 0, 10, 20), 1)), null);
        assertThrows(IllegalArgumentException.class, () -> t.complete(step, List.of(new Recovery(1, 7, 0))));
    }

    @Test
    void finishAddsNothingByDefault() {
        MultiObjectTracker t = create();
        List<TrackedObject> written = busyScene(3).run(t, true, null);
        assertEquals(List.of(), t.finish());
        assertEquals(written, t.finish(written), "online, the complete result is what was written");
    }

    @Test
    void crossingPeopleWithHistogramsKeepTheirIds() {
        SyntheticScene s = busyScene(21);
        Map<Integer, Set<Integer>> ids = s.idsPerPerson(s.run(create(), true, null));
        assertEquals(1, ids.get(1).size(), ids.toString());
        assertEquals(1, ids.get(2).size(), ids.toString());
        assertFalse(ids.get(1).equals(ids.get(2)));
    }
}
