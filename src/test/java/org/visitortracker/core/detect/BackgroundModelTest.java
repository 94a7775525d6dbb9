package org.visitortracker.core.detect;

import org.junit.jupiter.api.Test;
import org.opencv.core.Core;
import org.opencv.core.Mat;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;
import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.core.model.Detection;

import java.util.List;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class BackgroundModelTest {

    private static final DetectorConfig CFG = DetectorConfig.from(Settings.of(java.util.Map.of(
            "detector.method", "contour", "detector.contour.minArea", "100")));

    @Test
    void movingRectangleIsForegroundAndStaticSceneIsNot() {
        SyntheticScene scene = new SyntheticScene(320, 240, 11);
        try (BackgroundModel bg = new BackgroundModel(CFG)) {
            for (int i = 0; i < 30; i++) {
                Mat f = scene.frame();
                bg.apply(f);
                f.release();
            }
            assertFalse(bg.hasMotion(), "static scene: foreground fraction " + bg.motionFraction());
            ContourDetector contours = new ContourDetector(CFG);
            for (int i = 0; i < 10; i++) {
                Mat f = scene.frame();
                Rect r = new Rect(40 + 12 * i, 100, 24, 60);
                SyntheticScene.person(f, r, new Scalar(20, 30, 230));
                Mat mask = bg.apply(f);
                assertTrue(bg.hasMotion());
                assertEquals(24 * 60 / (320.0 * 240), bg.motionFraction(), 0.004);
                List<Detection> d = contours.detect(31 + i, mask);
                assertEquals(1, d.size(), "frame " + i + ": " + d);
                assertTrue(d.get(0).box().iou(new BoundingBox(r.x, r.y, r.width, r.height)) > 0.85, d.get(0).box().toString());
                assertEquals(31 + i, d.get(0).frame());
                f.release();
            }
        }
    }

    @Test
    void shadowsAreNotForeground() {
        SyntheticScene scene = new SyntheticScene(320, 240, 5);
        try (BackgroundModel bg = new BackgroundModel(CFG)) {
            for (int i = 0; i < 30; i++) bg.apply(scene.frame());
            Mat f = scene.frame();
            Rect shadow = new Rect(150, 150, 80, 40);
            SyntheticScene.shadow(f, shadow);
            Mat mask = bg.apply(f);
            double fgInShadow = Core.countNonZero(mask.submat(shadow)) / (double) shadow.area();
            assertTrue(fgInShadow < 0.05, "shadow pixels counted as foreground: " + fgInShadow);
        }
    }

    @Test
    void maskHasTheFrameSizeAtReducedScale() {
        DetectorConfig half = DetectorConfig.from(Settings.of(java.util.Map.of("detector.scale", "0.5")));
        SyntheticScene scene = new SyntheticScene(320, 240, 3);
        try (BackgroundModel bg = new BackgroundModel(half)) {
            Mat m = bg.apply(scene.frame());
            assertEquals(320, m.cols());
            assertEquals(240, m.rows());
            assertEquals(1, bg.framesSeen());
        }
    }

    @Test
    void configRejectsOutOfRangeValuesNamingTheKey() {
        ConfigException e = assertThrows(ConfigException.class,
                () -> DetectorConfig.from(Settings.of(java.util.Map.of("detector.mog2.varThreshold", "0"))));
        assertEquals("detector.mog2.varThreshold", e.key());
        e = assertThrows(ConfigException.class, () -> DetectorConfig.from(Settings.of(java.util.Map.of("detector.method", "magic"))));
        assertEquals("detector.method", e.key());
        assertEquals(DetectorConfig.Method.FUSION, DetectorConfig.defaults().method());
    }
}
