package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.core.model.BoundingBox;

import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

class KalmanBoxFilterTest {

    private static KalmanBoxFilter filter(BoundingBox b) {
        TrackerConfig c = TrackerConfig.defaults();
        return new KalmanBoxFilter(b, c.kalmanPositionNoise(), c.kalmanVelocityNoise(), c.kalmanMeasurementNoise(), c.kalmanAspectNoise(),
                c.kalmanHeightFactor());
    }

    @Test
    void learnsConstantVelocityAndCoastsOnIt() {
        KalmanBoxFilter kf = filter(new BoundingBox(100, 50, 40, 100));
        for (int f = 1; f <= 30; f++) {
            kf.predict();
            kf.update(new BoundingBox(100 + 5 * f, 50 - 2 * f, 40, 100));
        }
        assertEquals(5, kf.vx(), 0.3);
        assertEquals(-2, kf.vy(), 0.3);
        double cx = kf.box().centerX();
        for (int i = 0; i < 10; i++) kf.predict();
        assertEquals(cx + 50, kf.box().centerX(), 3);
        assertEquals(40, kf.box().width(), 1);
        assertEquals(100, kf.box().height(), 1);
    }

    @Test
    void smoothsMeasurementNoiseOfAStandingPerson() {
        Random rnd = new Random(7);
        BoundingBox truth = new BoundingBox(200, 100, 40, 100);
        KalmanBoxFilter kf = filter(truth);
        double rawErr = 0, filtErr = 0;
        for (int f = 1; f <= 200; f++) {
            BoundingBox z = truth.translate(3 * rnd.nextGaussian(), 3 * rnd.nextGaussian());
            kf.predict();
            kf.update(z);
            if (f > 20) {
                rawErr += Math.hypot(z.centerX() - truth.centerX(), z.centerY() - truth.centerY());
                filtErr += Math.hypot(kf.box().centerX() - truth.centerX(), kf.box().centerY() - truth.centerY());
            }
        }
        assertTrue(filtErr < 0.8 * rawErr, "filtered error " + filtErr + " vs raw " + rawErr);
    }

    @Test
    void aLargerSizeNoiseMovesTheSizeLessButNotTheCentre() {
        BoundingBox start = new BoundingBox(100, 50, 40, 100);
        BoundingBox jump = new BoundingBox(110, 40, 50, 130);
        KalmanBoxFilter trusted = filter(start), doubted = filter(start);
        for (KalmanBoxFilter kf : List.of(trusted, doubted)) {
            for (int f = 0; f < 10; f++) { kf.predict(); kf.update(start); }
            kf.predict();
        }
        trusted.update(jump, 1);
        doubted.update(jump, 3);
        assertEquals(trusted.box().centerX(), doubted.box().centerX(), 1e-9);
        assertEquals(trusted.box().centerY(), doubted.box().centerY(), 1e-9);
        assertTrue(doubted.box().height() < trusted.box().height() - 5, doubted.box() + " vs " + trusted.box());
        assertTrue(doubted.box().height() > 100);
    }

    @Test
    void shrinkingBoxNeverGoesThroughZero() {
        KalmanBoxFilter kf = filter(new BoundingBox(0, 0, 40, 100));
        for (int f = 1; f <= 10; f++) {
            kf.predict();
            kf.update(new BoundingBox(0, 0, 40 - 3 * f, 100 - 8 * f));
        }
        for (int i = 0; i < 100; i++) kf.predict();
        assertTrue(kf.box().height() >= 1 && kf.box().width() > 0, kf.box().toString());
    }

    @Test
    void resetPlacesTheBoxAndKeepsTheGivenVelocity() {
        KalmanBoxFilter kf = filter(new BoundingBox(0, 0, 40, 100));
        kf.reset(new BoundingBox(300, 200, 50, 120), 4, -1);
        assertEquals(325, kf.box().centerX(), 1e-9);
        kf.predict();
        assertEquals(329, kf.box().centerX(), 1e-9);
        assertEquals(259, kf.box().centerY(), 1e-9);
    }
}
