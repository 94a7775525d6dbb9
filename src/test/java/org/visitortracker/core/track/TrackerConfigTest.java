package org.visitortracker.core.track;

import org.junit.jupiter.api.Test;
import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

import java.lang.reflect.RecordComponent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

class TrackerConfigTest {

    @Test
    void defaults() {
        TrackerConfig c = TrackerConfig.defaults();
        assertEquals(TrackerConfig.Method.VISITOR, c.method());
        assertEquals(0.8, c.similarityThreshold());
        assertEquals(3, c.minHits());
        assertEquals(3, c.maxAge());
        assertFalse(c.interpolate());
    }

    @Test
    void readsTrackerKeys() {
        TrackerConfig c = TrackerConfig.from(Settings.of(Map.of(
                "tracker.method", "paper", "tracker.similarity-threshold", "0.75",
                "tracker.min-hits", "5", "tracker.low-score-stage", "false")));
        assertEquals(TrackerConfig.Method.PAPER, c.method());
        assertEquals(0.75, c.similarityThreshold());
        assertEquals(5, c.minHits());
        assertFalse(c.lowScoreStage());
    }

    @Test
    void badValuesNameTheKeyAndTheRange() {
        ConfigException e = assertThrows(ConfigException.class,
                () -> TrackerConfig.from(Settings.of(Map.of("tracker.similarity-threshold", "1.5"))));
        assertEquals("tracker.similarity-threshold", e.key());
        assertTrue(e.getMessage().contains("-1.0 to 1.0"), e.getMessage());

        e = assertThrows(ConfigException.class, () -> TrackerConfig.from(Settings.of(Map.of("tracker.method", "sort"))));
        assertEquals("tracker.method", e.key());
        assertTrue(e.getMessage().contains("visitor, paper"), e.getMessage());

        e = assertThrows(ConfigException.class, () -> TrackerConfig.from(Settings.of(Map.of("tracker.low-score-size-noise", "0.5"))));
        assertEquals("tracker.low-score-size-noise", e.key());

        e = assertThrows(ConfigException.class, () -> TrackerConfig.from(Settings.of(Map.of("tracker.histogram-alpha", "0"))));
        assertEquals("tracker.histogram-alpha", e.key());
        assertTrue(e.getMessage().contains("above 0 up to 1"), e.getMessage());
    }

    @Test
    void compactConstructorValidatesToo() {
        TrackerConfig d = TrackerConfig.defaults();
        ConfigException e = assertThrows(ConfigException.class, () -> new TrackerConfig(d.method(), d.similarityThreshold(),
                d.paperIouThreshold(), d.histogramAlpha(), d.iouThreshold(), 0, d.minHitsSeconds(), d.maxAge(), d.maxAgeSeconds(), d.minCoastSeconds(), d.highScore(), d.lowScoreStage(),
                d.lowIouThreshold(), d.lowScoreSizeNoise(), d.trackScoreMargin(), d.appearanceWeight(), d.searchSeconds(), d.searchGate(), d.searchGateGrowth(),
                d.searchSizeRatio(), d.searchAppearanceWeight(), d.searchReentrySimilarity(), d.kalmanPositionNoise(), d.kalmanVelocityNoise(),
                d.kalmanMeasurementNoise(), d.kalmanAspectNoise(), d.kalmanHeightFactor(), d.interpolate(), d.interpolateMaxGapSeconds(), d.smoothSeconds(),
                d.appearanceMeasure(), d.searchMinSimilarity(), d.searchYoungTracks(), d.searchJointGate()));
        assertEquals("tracker.min-hits", e.key());
        assertEquals("tracker.min-hits: 0 is out of range; allowed 1 to 100", e.getMessage());
    }

    @Test
    void coastingIsCappedInSeconds() {
        TrackerConfig d = TrackerConfig.defaults();
        assertEquals(0.43, d.maxAgeSeconds());
        assertEquals(3, d.coastFrames(7), "3 frames at 7 fps are 0.43 s: the cap changes nothing there");
        assertEquals(3, d.coastFrames(14));
        assertEquals(2, d.coastFrames(14.0 / 3));
        assertEquals(1, d.coastFrames(2.5));
        assertEquals(1, d.coastFrames(0.5), "at least one frame");
        TrackerConfig none = TrackerConfig.from(Settings.of(Map.of("tracker.max-age", "0")));
        assertEquals(0, none.coastFrames(30));
        ConfigException e = assertThrows(ConfigException.class,
                () -> TrackerConfig.from(Settings.of(Map.of("tracker.max-age-seconds", "-1"))));
        assertEquals("tracker.max-age-seconds", e.key());
    }

    @Test
    void coastingHasAFloorInSeconds() {
        TrackerConfig d = TrackerConfig.defaults();
        assertEquals(0.13, d.minCoastSeconds());
        assertEquals(4, d.coastFrames(25), "3 frames at 25 fps are 0.12 s, below the floor");
        assertEquals(4, d.coastFrames(30));
        assertEquals(3, d.coastFrames(14), "the floor is 2 frames at 14 fps: max-age rules");
        TrackerConfig none = TrackerConfig.from(Settings.of(Map.of("tracker.max-age", "0")));
        assertEquals(0, none.coastFrames(30), "max-age 0 still means no coasting");
        TrackerConfig tight = TrackerConfig.from(Settings.of(Map.of("tracker.min-coast-seconds", "0.3", "tracker.max-age-seconds", "0.3")));
        assertEquals(9, tight.coastFrames(30));
        assertEquals(1, tight.coastFrames(2.5), "the cap still wins below one frame of it");
        ConfigException e = assertThrows(ConfigException.class,
                () -> TrackerConfig.from(Settings.of(Map.of("tracker.min-coast-seconds", "0.5"))));
        assertEquals("tracker.min-coast-seconds", e.key());
        assertTrue(e.getMessage().contains("max-age-seconds"), e.getMessage());
    }

    @Test
    void confirmationIsCappedInSecondsButNeedsTwoHits() {
        TrackerConfig d = TrackerConfig.defaults();
        assertEquals(0.43, d.minHitsSeconds());
        assertEquals(3, d.confirmationHits(7));
        assertEquals(3, d.confirmationHits(25));
        assertEquals(2, d.confirmationHits(14.0 / 3));
        assertEquals(2, d.confirmationHits(2.5), "never fewer than two hits");
        TrackerConfig one = TrackerConfig.from(Settings.of(Map.of("tracker.min-hits", "1")));
        assertEquals(1, one.confirmationHits(2.5));
    }

    @Test
    void secondsToFrames() {
        assertEquals(56, TrackerConfig.frames(8, 7));
        assertEquals(240, TrackerConfig.frames(8, 30));
    }

    /** agents.properties documents exactly the keys TrackerConfig reads, with their defaults. */
    @Test
    void agentsPropertiesTrackerSectionMatchesTheRecord() throws Exception {
        String base = System.getProperty("project.basedir", ".");
        Path file = Path.of(base, "agents.properties");
        assumeTrue(Files.exists(file), "agents.properties not found");
        Set<String> documented = new TreeSet<>();
        java.util.Properties p = new java.util.Properties();
        try (var r = Files.newBufferedReader(file)) { p.load(r); }
        for (String k : p.stringPropertyNames()) if (k.startsWith("tracker.")) documented.add(k);
        Set<String> expected = new TreeSet<>();
        for (RecordComponent rc : TrackerConfig.class.getRecordComponents()) {
            expected.add("tracker." + rc.getName().replaceAll("([A-Z])", "-$1").toLowerCase());
        }
        assertEquals(expected, documented);
        Settings s = Settings.load(file);
        assertEquals(TrackerConfig.defaults(), TrackerConfig.from(s), "the documented values are the defaults");
    }
}
