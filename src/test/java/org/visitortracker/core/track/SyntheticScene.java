package org.visitortracker.core.track;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.TrackedObject;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.TreeMap;

/**
 * Synthetic people walking on straight lines, with a fixed seed: per frame the detections (box jitter
 * of a pixel or so), a colour histogram per person (one dominant bin plus noise) and the true person
 * of each detection, so tests can count identity changes.
 */
final class SyntheticScene {
    static final int BINS = 16;

    record Person(int truth, int colour, double x0, double y0, double vx, double vy, double w, double h,
                  int first, int last, Set<Integer> hidden) {
        BoundingBox box(int f) {
            return new BoundingBox(x0 + vx * (f - first), y0 + vy * (f - first), w, h);
        }
    }

    final List<Person> people = new ArrayList<>();
    final TreeMap<Integer, List<Detection>> detections = new TreeMap<>();
    final TreeMap<Integer, List<ColorHistogram>> appearances = new TreeMap<>();
    final TreeMap<Integer, List<Integer>> truth = new TreeMap<>();
    final int frames;
    private final Random rnd;

    SyntheticScene(long seed, int frames) {
        this.rnd = new Random(seed);
        this.frames = frames;
    }

    SyntheticScene walk(int truth, int colour, double x0, double y0, double vx, double vy, int first, int last, int... hidden) {
        Set<Integer> h = new HashSet<>();
        for (int f : hidden) h.add(f);
        people.add(new Person(truth, colour, x0, y0, vx, vy, 40, 100, first, last, h));
        return this;
    }

    /** Hides frames from..to (inclusive) of the last person added. */
    SyntheticScene hide(int from, int to) {
        Person p = people.get(people.size() - 1);
        for (int f = from; f <= to; f++) p.hidden().add(f);
        return this;
    }

    SyntheticScene build(double score) {
        for (int f = 1; f <= frames; f++) {
            List<Detection> d = new ArrayList<>();
            List<ColorHistogram> a = new ArrayList<>();
            List<Integer> t = new ArrayList<>();
            for (Person p : people) {
                if (f < p.first() || f > p.last() || p.hidden().contains(f)) continue;
                BoundingBox b = p.box(f).translate(rnd.nextGaussian(), rnd.nextGaussian());
                d.add(new Detection(f, b, score));
                a.add(histogram(p.colour()));
                t.add(p.truth());
            }
            detections.put(f, d);
            appearances.put(f, a);
            truth.put(f, t);
        }
        return this;
    }

    ColorHistogram histogram(int colour) {
        float[] bins = new float[BINS];
        for (int i = 0; i < BINS; i++) bins[i] = (float) (0.02 * rnd.nextDouble());
        bins[colour % BINS] += 0.6f;
        bins[(colour + 1) % BINS] += 0.2f;
        return new ColorHistogram(bins);
    }

    /** Runs the tracker over the scene; returns every output line (update + finish). */
    List<TrackedObject> run(MultiObjectTracker tracker, boolean withAppearance, List<TrackerUpdate> updates) {
        List<TrackedObject> out = new ArrayList<>();
        for (int f = 1; f <= frames; f++) {
            TrackerUpdate u = tracker.update(f, detections.get(f), withAppearance ? appearances.get(f) : null);
            if (updates != null) updates.add(u);
            out.addAll(u.tracked());
        }
        return tracker.finish(out);
    }

    /** For each true person, the set of visitor ids the tracker wrote on it (the best-overlapping person, IoU >= 0.5). */
    Map<Integer, Set<Integer>> idsPerPerson(List<TrackedObject> out) {
        Map<Integer, Set<Integer>> m = new HashMap<>();
        for (TrackedObject o : out) {
            Person best = null;
            double bestIou = 0.5;
            for (Person p : people) {
                if (o.frame() < p.first() || o.frame() > p.last()) continue;
                double iou = p.box(o.frame()).iou(o.box());
                if (iou >= bestIou) { bestIou = iou; best = p; }
            }
            if (best != null) m.computeIfAbsent(best.truth(), k -> new HashSet<>()).add(o.visitorId());
        }
        return m;
    }
}
