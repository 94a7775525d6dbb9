package org.visitortracker.core.detect;

import org.junit.jupiter.api.Test;
import org.visitortracker.config.Settings;
import org.visitortracker.core.histogram.HistogramConfig;

import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;

import static org.junit.jupiter.api.Assertions.assertEquals;

/** agents.properties documents every detector and histogram key, with the defaults as values. */
class DetectorSettingsTest {

    @Test
    void agentsPropertiesHoldsTheDefaults() {
        Path file = Path.of(System.getProperty("project.basedir", "."), "agents.properties");
        Settings s = Settings.load(file);
        assertEquals(DetectorConfig.defaults(), DetectorConfig.from(s));
        assertEquals(HistogramConfig.defaults(), HistogramConfig.from(s));
        assertEquals(FrameSourceConfig.defaults(), FrameSourceConfig.from(s));
        // every key of the section is read by one of them
        Set<String> ours = new TreeSet<>();
        for (String k : s.unknownKeys()) if (k.startsWith("detector.") || k.startsWith("histogram.")) ours.add(k);
        assertEquals(Set.of(), ours);
    }
}
