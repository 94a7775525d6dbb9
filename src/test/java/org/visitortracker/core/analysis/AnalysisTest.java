package org.visitortracker.core.analysis;

import org.junit.jupiter.api.Test;
import org.visitortracker.core.model.EventType;
import org.visitortracker.core.model.Prediction;

import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.*;

class AnalysisTest {

    private static GroundPoint ground(int id, int frame, double x, double y) {
        return new GroundPoint(id, frame, Double.NaN, Double.NaN, x, y);
    }

    @Test
    void speedOfAWalkerIsMetresPerSecondAndOneAlarmPerExcursion() {
        SpeedEstimator s = new SpeedEstimator(10, 5, 2.0, 0.8);
        int alarms = 0;
        double last = 0;
        // walks at 1.5 m/s (0.15 m a frame at 10 fps), then runs at 3 m/s, then walks again, then runs again
        double x = 0;
        for (int f = 1; f <= 80; f++) {
            double v = (f > 20 && f <= 40) || f > 60 ? 0.3 : 0.15;
            x += v;
            SpeedEstimator.Reading r = s.update(ground(1, f, x, 0));
            if (r.alarm().isPresent()) {
                alarms++;
                assertEquals(EventType.SPEED_ALARM, r.alarm().get().type());
            }
            if (f == 15) assertEquals(1.5, r.speed(), 1e-9);
            last = r.speed();
        }
        assertEquals(3.0, last, 1e-9);
        assertEquals(2, alarms, "one alarm per run above the limit, re-armed below 0.8 x limit");
    }

    @Test
    void aOneFrameJumpIsNoRunnerButASustainedRunIs() {
        SpeedEstimator s = new SpeedEstimator(10, 3, 2.0, 0.8, 5);
        int alarms = 0, alarmFrame = -1;
        double x = 0;
        for (int f = 1; f <= 60; f++) {
            x += f == 10 ? 1.5 : f > 30 ? 0.4 : 0.1; // a 1.5 m jump at frame 10, running from frame 31
            var r = s.update(ground(1, f, x, 0));
            if (r.alarm().isPresent()) {
                alarms++;
                alarmFrame = f;
            }
        }
        assertEquals(1, alarms);
        assertTrue(alarmFrame > 30 && alarmFrame <= 40, "alarm at " + alarmFrame);
    }

    @Test
    void jitterDoesNotMakeAStandingVisitorFast() {
        // 3 cm of foot-point jitter at 7 fps, as a detector gives on PETS09
        SpeedEstimator s = new SpeedEstimator(7, 5, 2.0, 0.8);
        Random rnd = new Random(42);
        double max = 0;
        for (int f = 1; f <= 100; f++) {
            SpeedEstimator.Reading r = s.update(ground(3, f, 10 + rnd.nextGaussian() * 0.03, 5 + rnd.nextGaussian() * 0.03));
            assertTrue(r.alarm().isEmpty());
            max = Math.max(max, r.speed());
        }
        assertTrue(max < 1.0, "standing visitor measured at " + max + " m/s");
    }

    @Test
    void directionFollowsTheVelocityAndIsUnknownWhenStill() {
        DirectionEstimator d = new DirectionEstimator(4, 0.01);
        double deg = Double.NaN;
        for (int f = 1; f <= 5; f++) deg = d.update(ground(1, f, f * 0.1, f * 0.1));
        assertEquals(45, deg, 1e-6);
        for (int f = 1; f <= 5; f++) deg = d.update(ground(2, f, -f * 0.1, 0));
        assertEquals(180, deg, 1e-6);
        for (int f = 1; f <= 5; f++) deg = d.update(ground(4, f, 1, 1));
        assertTrue(Double.isNaN(deg));
    }

    @Test
    void depthFromGroundPlaneAndFromPinholeTilt() {
        DepthEstimator plane = new DepthEstimator(4, 30, 800, 288, 0, 0);
        assertEquals(5, plane.depth(new GroundPoint(1, 1, 0, 0, 3, 0)), 1e-9); // sqrt(3^2 + 4^2)
        DepthEstimator pin = new DepthEstimator(10, 45, 800, 288, Double.NaN, Double.NaN);
        // the principal row looks 45 degrees down: ground distance = height
        assertEquals(Math.hypot(10, 10), pin.depth(new GroundPoint(1, 1, 100, 288, Double.NaN, Double.NaN)), 1e-9);
        // lower rows are nearer
        assertTrue(pin.depth(new GroundPoint(1, 1, 100, 500, Double.NaN, Double.NaN)) < Math.hypot(10, 10));
        // above the horizon: infinitely far
        DepthEstimator flat = new DepthEstimator(10, 5, 800, 288, Double.NaN, Double.NaN);
        assertTrue(Double.isInfinite(flat.depth(new GroundPoint(1, 1, 0, 0, Double.NaN, Double.NaN))));
    }

    @Test
    void counterCountsPresentArrivalsDeparturesAndMaximum() {
        VisitorCounter c = new VisitorCounter();
        c.update(1, List.of(1, 2, 3), List.of());
        c.update(2, List.of(4), List.of(1));
        VisitorCounter.Count k = c.update(3, List.of(), List.of(2, 3, 99));
        assertEquals(1, k.present());
        assertEquals(4, k.arrivals());
        assertEquals(3, k.departures());
        assertEquals(3, c.maxPresent());
        assertEquals(1, c.frameOfMax());
    }

    @Test
    void predictorIsExactOnConstantVelocityAndScoresItsPredictions() {
        BehaviourPredictor p = new BehaviourPredictor(5, 3, 1.0);
        Prediction last = null;
        for (int f = 1; f <= 10; f++) {
            Prediction q = p.observe(7, f, 2.0 * f, 100 - f);
            if (q != null) last = q;
        }
        assertEquals(new Prediction(7, 10, 3, 26, 87), new Prediction(last.visitorId(), last.frame(), last.horizon(),
                Math.round(last.x() * 1e9) / 1e9, Math.round(last.y() * 1e9) / 1e9));
        assertEquals(0, p.meanError(), 1e-9);
        assertEquals(6, p.scoredPredictions()); // made at frames 2..7, checked at 5..10
    }

    @Test
    void dampedPredictionStopsShortOfTheStraightLine() {
        BehaviourPredictor p = new BehaviourPredictor(5, 10, 0.8);
        Prediction q = null;
        for (int f = 1; f <= 5; f++) q = p.observe(1, f, f, 0);
        assertTrue(q.x() > 5 && q.x() < 15, "damped: " + q.x());
    }
}
