package org.visitortracker.core.track;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.core.track.internal.GreedyMatcher;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The paper's tracker ("A Multi-Agent Framework for Visitor Tracking in Open Cultural Places"):
 * each detection's HSV histogram is compared by correlation (HISTCMP_CORREL) with the stored
 * visitors' histograms; the best one at or above {@code similarity-threshold} (0.8) is that visitor,
 * otherwise a new visitor is registered. No motion model.
 *
 * <p>What the paper leaves open and what we chose:
 * <ul>
 *   <li>Two detections may pick the same visitor: we match one to one, best correlation first (greedy).</li>
 *   <li>How a stored histogram follows appearance changes: blended, model = (1-a) model + a new, a =
 *       {@code histogram-alpha}.</li>
 *   <li>Which visitors are compared: all stored ones, in two phases so that a search agent can do the
 *       second: visitors seen within {@code max-age} frames in {@link #associate}, the rest (forever, as
 *       the paper never deletes a visitor) in {@link HistogramSearch}. Departed is therefore always empty.</li>
 *   <li>Confirmation: none; a visitor is output from its first detection (the paper counts every blob).</li>
 *   <li>Without histograms (detections only) the rule cannot run. Fallback: a detection continues the
 *       visitor whose last box overlaps it most, IoU at least {@code paper-iou-threshold}; nothing is
 *       recovered after a miss. The same fallback applies to a single detection whose histogram is null.</li>
 * </ul>
 * The box written is the detection's own.
 */
public final class PaperTracker implements MultiObjectTracker {
    private static final int HISTORY = 30;
    private final TrackerConfig cfg;
    private final LostVisitorSearch search;
    private final Map<Integer, Visitor> active = new LinkedHashMap<>();
    private final Map<Integer, Visitor> lostVisitors = new HashMap<>();
    private int nextId = 1;
    private int lastFrame = Integer.MIN_VALUE;
    private AssociationStep pending;

    private static final class Visitor {
        final int id;
        ColorHistogram model;
        BoundingBox lastBox;
        int lastFrame;
        final ArrayDeque<TrackedObject> history = new ArrayDeque<>();

        Visitor(int id) { this.id = id; }
    }

    public PaperTracker(TrackerConfig cfg) {
        this(cfg, new HistogramSearch(cfg.similarityThreshold()));
    }

    public PaperTracker(TrackerConfig cfg, LostVisitorSearch search) {
        this.cfg = cfg;
        this.search = search;
    }

    @Override
    public LostVisitorSearch search() {
        return search;
    }

    @Override
    public AssociationStep associate(int frame, List<Detection> detections, List<ColorHistogram> appearances) {
        AssociationStep.checkInput(pending, lastFrame, frame, detections, appearances);
        List<Visitor> rows = new ArrayList<>(active.values());
        List<GreedyMatcher.Candidate> byHist = new ArrayList<>(), byIou = new ArrayList<>();
        for (int i = 0; i < rows.size(); i++) {
            Visitor v = rows.get(i);
            for (int j = 0; j < detections.size(); j++) {
                ColorHistogram a = appearances == null ? null : appearances.get(j);
                if (a != null && v.model != null) {
                    double sim = a.correlation(v.model);
                    if (sim >= cfg.similarityThreshold()) byHist.add(new GreedyMatcher.Candidate(i, j, sim));
                } else {
                    double iou = v.lastBox.iou(detections.get(j).box());
                    if (iou > 0 && iou >= cfg.paperIouThreshold()) byIou.add(new GreedyMatcher.Candidate(i, j, iou));
                }
            }
        }
        Set<Integer> takenRows = new HashSet<>(), takenCols = new HashSet<>();
        List<AssociationStep.Match> matches = new ArrayList<>();
        for (List<GreedyMatcher.Candidate> pass : List.of(byHist, byIou)) {
            for (GreedyMatcher.Candidate c : GreedyMatcher.match(pass, takenRows, takenCols)) {
                takenRows.add(c.row());
                takenCols.add(c.col());
                matches.add(new AssociationStep.Match(rows.get(c.row()).id, c.col(), 1 - c.score()));
            }
        }
        List<AssociationStep.UnmatchedDetection> unmatched = new ArrayList<>();
        for (int j = 0; j < detections.size(); j++) {
            if (!takenCols.contains(j)) {
                unmatched.add(new AssociationStep.UnmatchedDetection(j, detections.get(j), appearances == null ? null : appearances.get(j)));
            }
        }
        List<LostVisitor> newlyLost = new ArrayList<>();
        for (int i = 0; i < rows.size(); i++) {
            Visitor v = rows.get(i);
            if (!takenRows.contains(i) && frame - v.lastFrame > cfg.maxAge()) {
                newlyLost.add(new LostVisitor(v.id, v.lastBox, 0, 0, v.lastFrame, v.model, new ArrayList<>(v.history)));
            }
        }
        pending = new AssociationStep(frame, detections, appearances, matches, unmatched, newlyLost);
        return pending;
    }

    @Override
    public TrackerUpdate complete(AssociationStep step, List<Recovery> recoveries) {
        AssociationStep.checkCompletes(step, pending);
        pending = null;
        int frame = step.frame();
        List<Integer> born = new ArrayList<>(), lost = new ArrayList<>(), recovered = new ArrayList<>();
        List<TrackedObject> tracked = new ArrayList<>();
        for (AssociationStep.Match m : step.matches()) {
            tracked.add(observe(active.get(m.trackKey()), step, m.detectionIndex()));
        }
        for (LostVisitor l : step.newlyLost()) {
            lostVisitors.put(l.id(), active.remove(l.id()));
            lost.add(l.id());
        }
        Set<Integer> open = new HashSet<>(), taken = new HashSet<>();
        for (AssociationStep.UnmatchedDetection u : step.unmatched()) open.add(u.index());
        for (Recovery r : recoveries) {
            if (!open.contains(r.detectionIndex())) {
                throw new IllegalArgumentException("recovery of " + r.visitorId() + " names detection "
                        + r.detectionIndex() + ", which is not an unmatched detection of frame " + frame);
            }
            Visitor v = lostVisitors.get(r.visitorId());
            if (v == null || !taken.add(r.detectionIndex())) continue;
            lostVisitors.remove(v.id);
            active.put(v.id, v);
            tracked.add(observe(v, step, r.detectionIndex()));
            recovered.add(v.id);
        }
        for (AssociationStep.UnmatchedDetection u : step.unmatched()) {
            if (taken.contains(u.index())) continue;
            Visitor v = new Visitor(nextId++);
            active.put(v.id, v);
            tracked.add(observe(v, step, u.index()));
            born.add(v.id);
        }
        lastFrame = frame;
        tracked.sort((a, b) -> Integer.compare(a.visitorId(), b.visitorId()));
        return new TrackerUpdate(frame, tracked, born, lost, recovered, List.of());
    }

    private TrackedObject observe(Visitor v, AssociationStep step, int index) {
        Detection d = step.detections().get(index);
        ColorHistogram a = step.appearances() == null ? null : step.appearances().get(index);
        if (a != null) v.model = v.model == null ? a : v.model.blend(a, cfg.histogramAlpha());
        v.lastBox = d.box();
        v.lastFrame = step.frame();
        TrackedObject t = new TrackedObject(step.frame(), v.id, d.box(), d.confidence());
        v.history.addLast(t);
        if (v.history.size() > HISTORY) v.history.removeFirst();
        return t;
    }

    @Override
    public List<TrackedObject> finish() {
        return List.of();
    }
}
