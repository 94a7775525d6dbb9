package org.visitortracker.core.track;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.core.track.internal.GatedAssignment;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Our tracker: SORT (Bewley et al. 2016) extended.
 * <ul>
 *   <li>Per track a constant-velocity {@link KalmanBoxFilter} (Kalman 1960), state [cx, cy, a, h] and rates.</li>
 *   <li>Stage 1: tracks x detections scored at least {@code high-score}; cost 1 - IoU(predicted, detection)
 *       + appearance-weight * (1 - histogram correlation) when both histograms exist (soft, never a gate);
 *       gate IoU >= {@code iou-threshold}; exact assignment (Hungarian, Kuhn 1955).</li>
 *   <li>Stage 2 (ByteTrack, Zhang et al. 2022): tracks left over x lower-scored detections, IoU only,
 *       gate {@code low-iou-threshold}; unmatched low-scored detections are dropped, never start tracks.</li>
 *   <li>Confirmation after {@code min-hits} hits (at most {@code min-hits-seconds},
 *       {@link TrackerConfig#confirmationHits}; tentative tracks die at their first miss); confirmed
 *       tracks coast {@code max-age} frames (at most {@code max-age-seconds}, at least {@code min-coast-seconds}, {@link TrackerConfig#coastFrames})
 *       on the filter's prediction, then are lost: handed to the
 *       {@link LostVisitorSearch} for {@code search-seconds}, after which they depart.</li>
 *   <li>With histograms, the search may also give a lost visitor a track confirmed while the visitor was
 *       still coasting (see {@code young}); the visitor takes the track over and the young id departs.</li>
 *   <li>Track support: a track is confirmed, and written, only while the mean score of its detections is at
 *       least {@code high-score - track-score-margin} (tracks living on lower-scored boxes are mostly false);
 *       a lower-scored box updates the filter's size with {@code low-score-size-noise} times the noise, as
 *       such boxes are measured to be worse in size far more than in position (docs/tracker.md).</li>
 *   <li>A visitor id is given at confirmation, so ids are 1, 2, 3... without gaps.</li>
 * </ul>
 * As SORT, the first {@code min-hits} frames of the stream confirm at once, and only tracks updated in the
 * frame are written (the filtered box).
 */
public final class VisitorTracker implements MultiObjectTracker {
    private static final int HISTORY = 30;

    private final TrackerConfig cfg;
    private final int maxLostFrames;
    private final double smoothFrames;
    private final int maxAge;
    private final int minHits;
    private final int maxGap;
    private final double minTrackScore;
    private final LostVisitorSearch search;
    private final List<Track> active = new ArrayList<>();
    private final Map<Integer, Track> lostTracks = new LinkedHashMap<>();
    private final List<TrackedObject> written = new ArrayList<>();
    private int nextKey = 1;
    private int nextVisitorId = 1;
    private int lastFrame = Integer.MIN_VALUE;
    private int firstFrame = Integer.MIN_VALUE;
    private AssociationStep pending;

    public VisitorTracker(TrackerConfig cfg, double frameRate) {
        this(cfg, frameRate, new MotionAppearanceSearch(cfg, frameRate));
    }

    public VisitorTracker(TrackerConfig cfg, double frameRate, LostVisitorSearch search) {
        if (!(frameRate > 0)) throw new IllegalArgumentException("frame rate must be > 0, got " + frameRate);
        this.cfg = cfg;
        this.maxLostFrames = TrackerConfig.frames(cfg.searchSeconds(), frameRate);
        this.maxAge = cfg.coastFrames(frameRate);
        this.minHits = cfg.confirmationHits(frameRate);
        this.maxGap = TrackerConfig.frames(cfg.interpolateMaxGapSeconds(), frameRate);
        this.smoothFrames = cfg.smoothSeconds() * frameRate;
        this.search = search;
        this.minTrackScore = cfg.highScore() - cfg.trackScoreMargin();
    }

    private final class Track {
        final int key;
        int id;
        KalmanBoxFilter kf;
        int hits;
        int misses;
        int lastFrame;
        final int startFrame;
        int predictedTo;
        BoundingBox lastBox;
        double score;
        double scoreSum;
        ColorHistogram model;
        final ArrayDeque<TrackedObject> history = new ArrayDeque<>();

        Track(int frame, Detection d, ColorHistogram app) {
            key = nextKey++;
            startFrame = frame;
            kf = new KalmanBoxFilter(d.box(), cfg.kalmanPositionNoise(), cfg.kalmanVelocityNoise(),
                    cfg.kalmanMeasurementNoise(), cfg.kalmanAspectNoise(), cfg.kalmanHeightFactor());
            predictedTo = frame;
            observe(frame, d, app, false);
        }

        void observe(int frame, Detection d, ColorHistogram app, boolean filter) {
            if (filter) kf.update(d.box(), d.confidence() < cfg.highScore() ? cfg.lowScoreSizeNoise() : 1);
            hits++;
            scoreSum += d.confidence();
            misses = 0;
            lastFrame = frame;
            lastBox = d.box();
            score = d.confidence();
            if (app != null) model = model == null ? app : model.blend(app, cfg.histogramAlpha());
            history.addLast(new TrackedObject(frame, id, d.box(), d.confidence()));
            if (history.size() > HISTORY) history.removeFirst();
        }

        boolean confirmed() { return id != 0; }

        /** Mean score of the detections this track was matched to: its support, as in a track score. */
        boolean supported() { return scoreSum / hits >= minTrackScore; }

        LostVisitor snapshot() {
            return new LostVisitor(id, lastBox, kf.vx(), kf.vy(), lastFrame, model, new ArrayList<>(history));
        }
    }

    @Override
    public LostVisitorSearch search() {
        return search;
    }

    @Override
    public AssociationStep associate(int frame, List<Detection> detections, List<ColorHistogram> appearances) {
        AssociationStep.checkInput(pending, lastFrame, frame, detections, appearances);
        if (firstFrame == Integer.MIN_VALUE) firstFrame = frame;
        for (Track t : active) {
            while (t.predictedTo < frame) { t.kf.predict(); t.predictedTo++; }
            t.misses = frame - t.lastFrame;
        }
        List<Integer> high = new ArrayList<>(), low = new ArrayList<>();
        for (int i = 0; i < detections.size(); i++) {
            (detections.get(i).confidence() >= cfg.highScore() ? high : low).add(i);
        }
        List<AssociationStep.Match> matches = new ArrayList<>();
        Set<Integer> matchedTracks = new HashSet<>();
        Set<Integer> matchedDets = new HashSet<>();

        assign(active, high, (t, p, d) -> {
            double iou = p.iou(detections.get(d).box());
            if (iou < cfg.iouThreshold() || iou <= 0) return Double.NaN;
            double c = 1 - iou;
            ColorHistogram a = appearances == null ? null : appearances.get(d);
            if (a != null && t.model != null) c += cfg.appearanceWeight() * (1 - cfg.similarity(a, t.model));
            return c;
        }, matches, matchedTracks, matchedDets);

        if (cfg.lowScoreStage() && !low.isEmpty()) {
            List<Track> rest = new ArrayList<>();
            for (Track t : active) if (!matchedTracks.contains(t.key)) rest.add(t);
            assign(rest, low, (t, p, d) -> {
                double iou = p.iou(detections.get(d).box());
                return iou < cfg.lowIouThreshold() || iou <= 0 ? Double.NaN : 1 - iou;
            }, matches, matchedTracks, matchedDets);
        }

        // The search also sees detections that only continue an unconfirmed track: a visitor coming back
        // from an occlusion outside the search gate is then still found once the gate has widened.
        Map<Integer, Track> byKey = new HashMap<>();
        for (Track t : active) byKey.put(t.key, t);
        Set<Integer> tentativeDets = new HashSet<>();
        Map<Integer, Integer> youngStart = new HashMap<>();
        for (AssociationStep.Match m : matches) {
            Track t = byKey.get(m.trackKey());
            if (!t.confirmed()) tentativeDets.add(m.detectionIndex());
            else if (young(t, frame, appearances)) youngStart.put(m.detectionIndex(), t.startFrame);
        }
        List<AssociationStep.UnmatchedDetection> unmatched = new ArrayList<>();
        for (int d = 0; d < detections.size(); d++) {
            boolean free = !matchedDets.contains(d) && detections.get(d).confidence() >= cfg.highScore();
            if (free || tentativeDets.contains(d) || youngStart.containsKey(d)) {
                unmatched.add(new AssociationStep.UnmatchedDetection(d, detections.get(d),
                        appearances == null ? null : appearances.get(d), youngStart.get(d)));
            }
        }
        List<LostVisitor> newlyLost = new ArrayList<>();
        for (Track t : active) {
            if (!matchedTracks.contains(t.key) && t.confirmed() && t.misses > maxAge) newlyLost.add(t.snapshot());
        }
        pending = new AssociationStep(frame, detections, appearances, matches, unmatched, newlyLost);
        return pending;
    }

    /** Cost of giving detection {@code d} to track {@code t} predicted at {@code p}; NaN outside the gate. */
    private interface Cost {
        double of(Track t, BoundingBox p, int d);
    }

    /** One association stage: exact minimum-cost assignment of {@code tracks} x {@code dets}, recorded as matches. */
    private static void assign(List<Track> tracks, List<Integer> dets, Cost cost, List<AssociationStep.Match> matches,
                               Set<Integer> matchedTracks, Set<Integer> matchedDets) {
        double[][] c = new double[tracks.size()][dets.size()];
        for (int i = 0; i < tracks.size(); i++) {
            Track t = tracks.get(i);
            BoundingBox p = t.kf.box();
            for (int j = 0; j < dets.size(); j++) c[i][j] = cost.of(t, p, dets.get(j));
        }
        for (GatedAssignment.Pair pair : GatedAssignment.solve(c)) {
            Track t = tracks.get(pair.row());
            int d = dets.get(pair.col());
            matches.add(new AssociationStep.Match(t.key, d, pair.cost()));
            matchedTracks.add(t.key);
            matchedDets.add(d);
        }
    }

    @Override
    public TrackerUpdate complete(AssociationStep step, List<Recovery> recoveries) {
        AssociationStep.checkCompletes(step, pending);
        pending = null;
        int frame = step.frame();
        List<Detection> dets = step.detections();
        List<ColorHistogram> apps = step.appearances();
        Map<Integer, Integer> merged = new LinkedHashMap<>();
        List<Integer> born = new ArrayList<>(), lost = new ArrayList<>(), recovered = new ArrayList<>(), departed = new ArrayList<>();
        boolean warmUp = frame < firstFrame + minHits;

        Map<Integer, Track> byKey = new HashMap<>();
        for (Track t : active) byKey.put(t.key, t);
        Map<Integer, AssociationStep.UnmatchedDetection> open = new HashMap<>();
        for (AssociationStep.UnmatchedDetection u : step.unmatched()) open.put(u.index(), u);
        Map<Integer, Track> claimed = new LinkedHashMap<>();
        Set<Integer> claimedIds = new HashSet<>();
        Set<Integer> newlyLostIds = new HashSet<>();
        for (LostVisitor v : step.newlyLost()) newlyLostIds.add(v.id());
        for (Recovery r : recoveries) {
            if (!open.containsKey(r.detectionIndex())) {
                throw new IllegalArgumentException("recovery of " + r.visitorId() + " names detection "
                        + r.detectionIndex() + ", which is not an unmatched detection of frame " + frame);
            }
            Track t = lostTracks.get(r.visitorId());
            if (t == null && newlyLostIds.contains(r.visitorId())) {
                for (Track a : active) if (a.id == r.visitorId()) t = a;
            }
            // A search running in another agent may answer for a visitor that meanwhile departed: ignore it.
            // A young track may be taken over only by a visitor last seen before it started (the search's rule).
            Integer youngSince = open.get(r.detectionIndex()).youngTrackStart();
            if (t == null || youngSince != null && youngSince <= t.lastFrame) continue;
            if (claimed.containsKey(r.detectionIndex()) || !claimedIds.add(t.id)) continue;
            claimed.put(r.detectionIndex(), t);
        }

        Set<Integer> matched = new HashSet<>();
        Set<Integer> absorbed = new HashSet<>();
        Set<Integer> usedDets = new HashSet<>();
        for (AssociationStep.Match m : step.matches()) {
            Track t = byKey.get(m.trackKey());
            int di = m.detectionIndex();
            usedDets.add(di);
            Track visitor = claimed.get(di);
            if (visitor != null) {
                // The recovered visitor takes over the unconfirmed (or young) track's filter: it has the current velocity.
                visitor.kf = t.kf;
                visitor.kf.update(dets.get(di).box());
                visitor.predictedTo = frame;
                visitor.observe(frame, dets.get(di), apps == null ? null : apps.get(di), false);
                absorbed.add(t.key);
                if (t.confirmed()) { // the young visitor was the recovered one
                    departed.add(t.id);
                    merged.put(t.id, visitor.id);
                }
                continue;
            }
            t.observe(frame, dets.get(di), apps == null ? null : apps.get(di), true);
            matched.add(t.key);
            if (!t.confirmed() && (t.hits >= minHits || warmUp) && t.supported()) confirm(t, born);
        }
        for (Iterator<Track> it = active.iterator(); it.hasNext(); ) {
            Track t = it.next();
            if (absorbed.contains(t.key)) { it.remove(); continue; }
            if (matched.contains(t.key) || claimedIds.contains(t.id) && t.confirmed()) continue;
            if (!t.confirmed()) {
                it.remove();
            } else if (newlyLostIds.contains(t.id)) {
                it.remove();
                lostTracks.put(t.id, t);
                lost.add(t.id);
            }
        }
        for (Map.Entry<Integer, Track> e : claimed.entrySet()) {
            int di = e.getKey();
            Track t = e.getValue();
            if (!usedDets.contains(di)) {
                Detection d = dets.get(di);
                int gap = frame - t.lastFrame;
                double vx = (d.box().centerX() - t.lastBox.centerX()) / gap;
                double vy = (d.box().centerY() - t.lastBox.centerY()) / gap;
                t.kf.reset(d.box(), vx, vy);
                t.predictedTo = frame;
                t.observe(frame, d, apps == null ? null : apps.get(di), false);
            }
            lostTracks.remove(t.id);
            if (!active.contains(t)) active.add(t);
            recovered.add(t.id);
        }

        for (AssociationStep.UnmatchedDetection u : step.unmatched()) {
            if (claimed.containsKey(u.index()) || usedDets.contains(u.index())) continue;
            Track t = new Track(frame, u.detection(), u.appearance());
            active.add(t);
            if (warmUp || minHits <= 1) confirm(t, born);
        }

        for (Iterator<Track> it = lostTracks.values().iterator(); it.hasNext(); ) {
            Track t = it.next();
            if (frame - t.lastFrame > maxLostFrames) {
                it.remove();
                departed.add(t.id);
            }
        }

        List<TrackedObject> tracked = new ArrayList<>();
        for (Track t : active) {
            if (t.confirmed() && t.lastFrame == frame && t.supported()) tracked.add(new TrackedObject(frame, t.id, t.kf.box(), t.score));
        }
        if (cfg.interpolate()) written.addAll(tracked);
        lastFrame = frame;
        return new TrackerUpdate(frame, tracked, born, lost, recovered, departed, merged);
    }

    /**
     * A confirmed track young enough to have been started while a visitor it continues was still coasting
     * (a visitor is lost only after its coasting frames, a new track is confirmed after
     * {@code min-hits}: someone who turns round or whose box jumps gets a new id before the old one is
     * searched for). The search may give such a track's detection back to a lost visitor, who then takes
     * the track over; the young id departs. Only with histograms: taking over a confirmed visitor needs
     * appearance evidence (the search's appearance gate), motion alone does not suffice.
     */
    private boolean young(Track t, int frame, List<ColorHistogram> appearances) {
        return cfg.searchYoungTracks() && appearances != null && t.confirmed()
                && frame - t.startFrame <= maxAge + minHits;
    }

    private void confirm(Track t, List<Integer> born) {
        t.id = nextVisitorId++;
        List<TrackedObject> h = new ArrayList<>(t.history);
        t.history.clear();
        for (TrackedObject o : h) t.history.addLast(new TrackedObject(o.frame(), t.id, o.box(), o.confidence()));
        born.add(t.id);
    }

    @Override
    public List<TrackedObject> finish() {
        if (!cfg.interpolate()) return List.of();
        return GapInterpolator.fill(written, maxGap);
    }

    /** Offline ({@code tracker.interpolate}): the gaps filled, then every visitor's boxes smoothed. */
    @Override
    public List<TrackedObject> finish(List<TrackedObject> all) {
        if (!cfg.interpolate()) return new ArrayList<>(all);
        return TrackSmoother.fillAndSmooth(all, maxGap, smoothFrames);
    }
}
