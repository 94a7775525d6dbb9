package org.visitortracker.pipeline;

import org.opencv.core.Mat;
import org.visitortracker.core.analysis.BehaviourPredictor;
import org.visitortracker.core.analysis.DepthEstimator;
import org.visitortracker.core.analysis.DirectionEstimator;
import org.visitortracker.core.analysis.GroundPoint;
import org.visitortracker.core.analysis.GroundProjection;
import org.visitortracker.core.analysis.SpeedEstimator;
import org.visitortracker.core.analysis.VisitorCounter;
import org.visitortracker.core.model.ColorHistogram;
import org.visitortracker.core.model.Detection;
import org.visitortracker.core.model.EventType;
import org.visitortracker.core.model.PathPoint;
import org.visitortracker.core.model.Prediction;
import org.visitortracker.core.model.TrackedObject;
import org.visitortracker.core.model.VisitorEvent;
import org.visitortracker.core.track.MultiObjectTracker;
import org.visitortracker.core.track.TrackerUpdate;
import org.visitortracker.mot.MotFile;
import org.visitortracker.store.VisitorStore;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The whole tracker in one thread, no agents: the paper's "without MAS" configuration, and the fast
 * path of benchmark sweeps. It calls the same core objects in the same order as the agents do, so
 * its results file is identical to the agents' (a test checks this).
 */
public final class SingleThreadRunner {
    private SingleThreadRunner() {}

    public static Map<String, Map<String, Object>> run(RunContext ctx) {
        PipelineFactory f = ctx.factory();
        VisitorStore store = ctx.store();
        MultiObjectTracker tracker = f.newTracker();
        Stages.AppearanceStage appearance = f.newAppearanceStage();
        GroundProjection ground = f.groundProjection();
        SpeedEstimator speed = f.newSpeedEstimator();
        DirectionEstimator direction = f.newDirectionEstimator();
        DepthEstimator depth = f.newDepthEstimator();
        BehaviourPredictor predictor = f.newPredictor();
        VisitorCounter counter = new VisitorCounter();
        List<TrackedObject> results = new ArrayList<>();
        int frames = 0, alarms = 0, lost = 0, recovered = 0, born = 0, merged = 0, reconnects = 0;
        long predictions = 0, pathPoints = 0;
        int max = f.maxFrames();
        try (Stages.FrameReader reader = f.openFrames(); Stages.MotionStage motion = f.newMotionStage();
             Stages.ObjectStage objects = f.newObjectStage()) {
            Mat bgr = reader == null ? null : new Mat();
            for (int k = 1; max <= 0 || k <= max; k++) {
                FrameData data;
                if (reader == null) {
                    data = FrameData.withoutPixels(k, f.width(), f.height());
                } else {
                    if (!reader.next(bgr)) break;
                    data = motion.process(k, bgr);
                }
                List<Detection> dets = objects.detect(data);
                List<ColorHistogram> hists = appearance.histograms(data, dets);
                TrackerUpdate u = tracker.update(k, dets, hists);
                frames++;
                born += u.born().size();
                merged += u.merged().size();
                lost += u.lost().size();
                recovered += u.recovered().size();
                results.addAll(u.tracked());
                VisitorCounter.Count c = counter.update(k, u.born(), u.departed());
                if (store != null) {
                    for (int id : u.born()) store.upsertVisitor(id, k, k, firstHistogram(dets, hists, u, id));
                    for (int id : u.departed()) store.upsertVisitor(id, k, k, null);
                    for (int id : u.born()) store.addEvent(new VisitorEvent(EventType.ARRIVAL, id, k, c.present(), "arrived"));
                    for (int id : u.departed()) store.addEvent(VisitorEvent.departure(id, k, c.present(), u.merged().get(id)));
                    for (int id : u.lost()) store.addEvent(new VisitorEvent(EventType.LOST, id, k, Double.NaN, "lost; handed to search"));
                    for (int id : u.recovered()) store.addEvent(new VisitorEvent(EventType.RECOVERED, id, k, Double.NaN, "found again by search"));
                }
                for (TrackedObject t : u.tracked()) {
                    GroundPoint g = GroundPoint.of(t, ground);
                    SpeedEstimator.Reading r = speed.update(g);
                    if (r.alarm().isPresent()) {
                        alarms++;
                        if (store != null) store.addEvent(r.alarm().get());
                    }
                    PathPoint p = new PathPoint(g.visitorId(), g.frame(), g.imageX(), g.imageY(), g.groundX(), g.groundY(),
                            r.speed(), direction.update(g), depth.depth(g));
                    pathPoints++;
                    Prediction pr = predictor.observe(g.visitorId(), g.frame(), g.imageX(), g.imageY());
                    if (store != null) {
                        store.addPathPoint(p);
                        if (pr != null) store.addPrediction(pr);
                    }
                    if (pr != null) predictions++;
                }
                for (int id : u.departed()) {
                    speed.forget(id);
                    direction.forget(id);
                    predictor.forget(id);
                }
                ctx.progress(new RunContext.Progress(k, counter.present(), born - merged));
            }
            results = tracker.finish(results);
            if (reader != null) reconnects = reader.reconnects();
        }
        if (ctx.resultsFile() != null) MotFile.writeResults(ctx.resultsFile(), results);
        if (store != null) store.flush().join();

        Map<String, Map<String, Object>> stats = new LinkedHashMap<>();
        stats.put("vt-motion-detection", Map.of("frames", frames, "reconnects", reconnects));
        stats.put("vt-control", Map.of("frames", frames, "speed_alarms", alarms, "visitor_agents_created", 0));
        stats.put("vt-histogram", Map.of("visitors_total", born - merged, "visitors_merged", merged, "lost", lost, "recovered", recovered));
        stats.put("vt-count", Map.of("visitors_present_max", counter.maxPresent(), "frame_of_max", counter.frameOfMax(),
                "arrivals", counter.arrivals(), "departures", counter.departures(), "present_at_end", counter.present()));
        stats.put("vt-speed", Map.of("speed_alarms", alarms));
        Map<String, Object> pred = new LinkedHashMap<>();
        pred.put("predictions", predictions);
        pred.put("horizon_frames", predictor.horizon());
        pred.put("scored", predictor.scoredPredictions());
        pred.put("mean_error_px", predictor.meanError());
        stats.put("vt-behaviour-prediction", pred);
        stats.put("vt-tracking", Map.of("results_lines", results.size(), "path_points", pathPoints, "lost", lost,
                "recovered", recovered, "unjoined_frames", 0));
        return stats;
    }

    /** The histogram of the detection a new visitor was born from (best IoU with its first box). */
    public static ColorHistogram firstHistogram(List<Detection> dets, List<ColorHistogram> hists, TrackerUpdate u, int id) {
        if (hists == null) return null;
        for (TrackedObject t : u.tracked()) {
            if (t.visitorId() != id) continue;
            int best = -1;
            double bestIou = 0;
            for (int i = 0; i < dets.size(); i++) {
                double iou = dets.get(i).box().iou(t.box());
                if (iou > bestIou) {
                    bestIou = iou;
                    best = i;
                }
            }
            return best < 0 ? null : hists.get(best);
        }
        return null;
    }
}
