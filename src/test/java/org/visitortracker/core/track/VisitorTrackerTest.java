package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class VisitorTrackerTest extends MultiObjectTrackerContractTest {

    @Override
    MultiObjectTracker create(TrackerConfig cfg, LostVisitorSearch search) {
        return new VisitorTracker(cfg, FPS, search);
    }

    @Override
    LostVisitorSearch newSearch(TrackerConfig cfg) {
        return new MotionAppearanceSearch(cfg, FPS);
    }

    private static TrackerConfig cfg(String... kv) {
        Settings s = Settings.empty();
        for (int i = 0; i < kv.length; i += 2) s = s.with(kv[i], kv[i + 1]);
        return TrackerConfig.from(s);
    }

    @Test
    void crossingPeopleWithoutHistogramsKeepTheirIds() {
        // Boxes overlap up to IoU ~0.45 at the crossing; the filter's velocity keeps them apart.
        SyntheticScene s = new SyntheticScene(3, 60)
                .walk(1, 0, 0, 100, 8, 0, 1, 60)
                .walk(2, 5, 480, 120, -8, 0, 1, 60)
                .build(0.95);
        Map<Integer, Set<Integer>> ids = s.idsPerPerson(s.run(create(), false, null));
        assertEquals(1, ids.get(1).size(), ids.toString());
        assertEquals(1, ids.get(2).size(), ids.toString());
        assertNotEquals(ids.get(1), ids.get(2));
    }

    @Test
    void anOcclusionGapIsBridgedByTheSearchOnMotionAlone() {
        // 1.5 s behind a lamp post at 10 fps, walking on at the same speed.
        SyntheticScene s = new SyntheticScene(4, 70).walk(1, 2, 20, 200, 5, 0.5, 1, 70).hide(25, 39).build(0.95);
        List<TrackerUpdate> ups = new ArrayList<>();
        Map<Integer, Set<Integer>> ids = s.idsPerPerson(s.run(create(), false, ups));
        assertEquals(Set.of(1), ids.get(1));
        assertTrue(ups.stream().anyMatch(u -> u.lost().contains(1)));
        assertTrue(ups.stream().anyMatch(u -> u.recovered().contains(1)));

        TrackerConfig noSearch = cfg("tracker.search-seconds", "0");
        Map<Integer, Set<Integer>> without = s.idsPerPerson(s.run(new VisitorTracker(noSearch, FPS), false, null));
        assertEquals(2, without.get(1).size(), "without the search the person comes back as a new visitor");
    }

    @Test
    void someoneComingBackTheOtherWayIsRecognisedByHistogram() {
        // Walks right out of view, comes back 3 s later walking left from the same border.
        SyntheticScene s = new SyntheticScene(5, 100)
                .walk(1, 6, 500, 100, 6, 0, 1, 30)
                .walk(1, 6, 680, 100, -6, 0, 61, 100)
                .walk(2, 12, 100, 300, 2, 0, 1, 100)
                .build(0.95);
        // a 3 s absence needs a search window longer than the default 2 s
        TrackerConfig c = cfg("tracker.search-seconds", "4");
        Map<Integer, Set<Integer>> with = s.idsPerPerson(s.run(create(c, newSearch(c)), true, null));
        assertEquals(1, with.get(1).size(), with.toString());
        Map<Integer, Set<Integer>> without = s.idsPerPerson(s.run(create(c, newSearch(c)), false, null));
        assertEquals(2, without.get(1).size(), "motion alone cannot explain the turn: " + without);
    }

    @Test
    void aLostVisitorTakesOverTheYoungTrackStartedWhileItCoasted() {
        // Walks right, turns round at frame 31: the prediction runs on to the right, so the IoU gate breaks
        // and the detections start a new track, confirmed before the visitor is declared lost.
        SyntheticScene s = new SyntheticScene(8, 80)
                .walk(1, 6, 100, 100, 12, 0, 1, 30)
                .walk(1, 6, 448, 100, -12, 0, 31, 60)
                .build(0.95);
        TrackerConfig on = TrackerConfig.defaults();
        assertTrue(on.searchYoungTracks());
        List<TrackerUpdate> ups = new ArrayList<>();
        List<TrackedObject> rows = s.run(create(on, newSearch(on)), true, ups);
        Set<Integer> late = new java.util.HashSet<>();
        for (TrackedObject o : rows) if (o.frame() >= 40) late.add(o.visitorId());
        assertEquals(Set.of(1), late, "the visitor who turned round keeps id 1");
        assertTrue(ups.stream().anyMatch(u -> u.departed().contains(2) && u.merged().equals(Map.of(2, 1))),
                "the young id departs when taken over, merged into visitor 1");
        assertTrue(ups.stream().anyMatch(u -> u.recovered().contains(1)));

        TrackerConfig off = cfg("tracker.search-young-tracks", "false");
        Set<Integer> lateOff = new java.util.HashSet<>();
        for (TrackedObject o : s.run(create(off, newSearch(off)), true, null)) if (o.frame() >= 40) lateOff.add(o.visitorId());
        assertEquals(Set.of(2), lateOff, "without the take-over the turn gives a new visitor");
        // without histograms nothing is taken over: motion alone is not evidence enough
        Set<Integer> lateNoHist = new java.util.HashSet<>();
        for (TrackedObject o : s.run(create(on, newSearch(on)), false, null)) if (o.frame() >= 40) lateNoHist.add(o.visitorId());
        assertEquals(Set.of(2), lateNoHist);
    }

    @Test
    void departsAfterTheSearchWindow() {
        SyntheticScene s = new SyntheticScene(6, 200).walk(1, 1, 20, 20, 3, 0, 1, 20).build(0.95);
        List<TrackerUpdate> ups = new ArrayList<>();
        s.run(create(), false, ups);
        TrackerConfig c = TrackerConfig.defaults();
        int lostAt = ups.stream().filter(u -> u.lost().contains(1)).findFirst().orElseThrow().frame();
        int departedAt = ups.stream().filter(u -> u.departed().contains(1)).findFirst().orElseThrow().frame();
        assertEquals(20 + c.maxAge() + 1, lostAt);
        assertEquals(20 + TrackerConfig.frames(c.searchSeconds(), FPS) + 1, departedAt);
    }

    @Test
    void coastsWithinMaxAgeSecondsAndMinCoastSeconds() {
        SyntheticScene s = new SyntheticScene(6, 60).walk(1, 1, 20, 20, 3, 0, 1, 20).build(0.95);
        for (double fps : new double[] {2.5, 7, 30}) {
            List<TrackerUpdate> ups = new ArrayList<>();
            s.run(new VisitorTracker(TrackerConfig.defaults(), fps), false, ups);
            int lostAt = ups.stream().filter(u -> u.lost().contains(1)).findFirst().orElseThrow().frame();
            // 3 frames are 1.2 s at 2.5 fps, beyond max-age-seconds (0.43): one frame of coasting there;
            // at 30 fps they are 0.1 s, below min-coast-seconds (0.13): four frames
            assertEquals(20 + (fps < 3 ? 1 : fps > 25 ? 4 : 3) + 1, lostAt, "at " + fps + " fps");
        }
    }

    @Test
    void confirmationNeedsMinHitsAfterTheWarmUp() {
        SyntheticScene s = new SyntheticScene(7, 40).walk(1, 1, 20, 20, 3, 0, 20, 40).build(0.95);
        List<TrackedObject> out = s.run(create(), false, null);
        int first = out.stream().mapToInt(TrackedObject::frame).min().orElseThrow();
        assertEquals(20 + TrackerConfig.defaults().minHits() - 1, first);
    }

    @Test
    void lowScoreDetectionsExtendTracksButNeverStartOne() {
        VisitorTracker t = new VisitorTracker(cfg("tracker.track-score-margin", "1"), FPS);
        List<TrackedObject> out = new ArrayList<>();
        for (int f = 1; f <= 30; f++) {
            double score = f <= 10 ? 0.99 : 0.6;
            List<Detection> d = new ArrayList<>();
            d.add(new Detection(f, new BoundingBox(10 + 3 * f, 50, 40, 100), score));
            d.add(new Detection(f, new BoundingBox(400, 300 + f, 40, 100), 0.6)); // a lone weak box
            out.addAll(t.update(f, d, null).tracked());
        }
        assertEquals(Set.of(1), out.stream().filter(o -> o.frame() > 10).map(TrackedObject::visitorId).collect(java.util.stream.Collectors.toSet()));
        assertEquals(30, out.stream().filter(o -> o.visitorId() == 1).count());
        assertTrue(out.stream().noneMatch(o -> o.box().x() > 300));
    }

    @Test
    void aTrackLivingOnLowerScoredBoxesStopsBeingWritten() {
        // Mean support 0.99 for 10 frames, then boxes at 0.6: the mean falls below 0.9 - 0.1 after 9 more.
        VisitorTracker t = new VisitorTracker(TrackerConfig.defaults(), FPS);
        List<TrackedObject> out = new ArrayList<>();
        for (int f = 1; f <= 30; f++) {
            double score = f <= 10 ? 0.99 : 0.6;
            out.addAll(t.update(f, List.of(new Detection(f, new BoundingBox(10 + 3 * f, 50, 40, 100), score)), null).tracked());
        }
        assertEquals(19, out.stream().mapToInt(TrackedObject::frame).max().orElseThrow());
        assertEquals(19, out.size());
    }

    @Test
    void aTrackOfMediocreBoxesIsNeverConfirmed() {
        // Boxes at 0.9 start a track, but with 0.6 boxes in between its mean stays at 0.75 < 0.8.
        TrackerUpdate last = null;
        VisitorTracker t = new VisitorTracker(TrackerConfig.defaults(), FPS);
        int born = 0;
        for (int f = 1; f <= 40; f++) {
            // A visitor seen from frame 1 is confirmed in the warm-up; the weak track starts at frame 10.
            List<Detection> d = new ArrayList<>();
            d.add(new Detection(f, new BoundingBox(10 + 3 * f, 50, 40, 100), 0.99));
            if (f >= 10) d.add(new Detection(f, new BoundingBox(400, 300 + f, 40, 100), f % 2 == 0 ? 0.9 : 0.6));
            last = t.update(f, d, null);
            born += last.born().size();
            assertTrue(last.tracked().stream().noneMatch(o -> o.box().x() > 300), "frame " + f);
        }
        assertEquals(1, born);
        assertEquals(1, last.tracked().size());
    }

    @Test
    void offlineInterpolationFillsTheGapOfARecoveredVisitor() {
        SyntheticScene s = new SyntheticScene(8, 50).walk(1, 2, 20, 200, 5, 0, 1, 50).hide(20, 26).build(0.95);
        VisitorTracker t = new VisitorTracker(cfg("tracker.interpolate", "true"), FPS);
        List<TrackedObject> out = new ArrayList<>();
        for (int f = 1; f <= s.frames; f++) out.addAll(t.update(f, s.detections.get(f), null).tracked());
        List<TrackedObject> extra = t.finish();
        assertEquals(7, extra.size());
        for (TrackedObject o : extra) {
            assertEquals(1, o.visitorId());
            SyntheticScene.Person p = s.people.get(0);
            assertTrue(p.box(o.frame()).iou(o.box()) > 0.7, o.toString());
        }
        // the complete offline result: the written rows and the filled ones, smoothed (tracker.smooth-seconds)
        List<TrackedObject> all = t.finish(out);
        assertEquals(out.size() + 7, all.size());
        for (TrackedObject o : all) assertTrue(s.people.get(0).box(o.frame()).iou(o.box()) > 0.7, o.toString());
    }
}
