package org.visitortracker.config;

import org.junit.jupiter.api.Test;
import org.visitortracker.pipeline.AnalysisConfig;
import org.visitortracker.platform.PlatformConfig;

import java.util.Map;

import static org.junit.jupiter.api.Assertions.*;

class SettingsTest {
    @Test
    void badValuesNameTheKeyAndTheRange() {
        ConfigException e = assertThrows(ConfigException.class,
                () -> AnalysisConfig.from(Settings.of(Map.of("analysis.speed-limit", "-3"))));
        assertEquals("analysis.speed-limit", e.key());
        assertTrue(e.getMessage().contains("0.0 to 1000000.0"), e.getMessage());
        e = assertThrows(ConfigException.class, () -> AnalysisConfig.from(Settings.of(Map.of("analysis.kinematics-window", "many"))));
        assertTrue(e.getMessage().startsWith("analysis.kinematics-window: 'many' is not a whole number"), e.getMessage());
        e = assertThrows(ConfigException.class, () -> AnalysisConfig.from(Settings.of(Map.of("analysis.visitor-agents", "maybe"))));
        assertEquals("analysis.visitor-agents", e.key());
    }

    @Test
    void platformRefusesANonLoopbackHostWhileLoopbackOnly() {
        ConfigException e = assertThrows(ConfigException.class,
                () -> PlatformConfig.from(Settings.of(Map.of("platform.host", "0.0.0.0"))));
        assertEquals("platform.host", e.key());
        PlatformConfig open = PlatformConfig.from(Settings.of(Map.of("platform.host", "0.0.0.0", "platform.loopback-only", "false")));
        assertEquals("0.0.0.0", open.host());
    }

    @Test
    void unknownKeysAreReported() {
        Settings s = Settings.of(Map.of("analysis.speed-limit", "3", "analysis.sped-limit", "3"));
        AnalysisConfig.from(s);
        assertEquals(java.util.Set.of("analysis.sped-limit"), s.unknownKeys());
    }

    static java.util.Set<String> fileKeys() {
        java.util.Properties p = new java.util.Properties();
        try (var r = java.nio.file.Files.newBufferedReader(java.nio.file.Path.of("agents.properties"))) {
            p.load(r);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        return p.stringPropertyNames();
    }

    @Test
    void everyDocumentedDefaultParses() {
        Settings s = Settings.load(java.nio.file.Path.of("agents.properties"));
        new org.visitortracker.pipeline.ConfiguredPipeline(
                new org.visitortracker.pipeline.RunSpec(null, java.nio.file.Path.of("src/test/resources/det-small.txt"), java.nio.file.Path.of("src/test/resources/seqinfo-small.ini"), null, 0), s);
        PlatformConfig.from(s);
        assertEquals(java.util.Set.of(), s.unknownKeys(), "agents.properties has keys no component reads");
        java.util.Set<String> undocumented = new java.util.TreeSet<>(s.usedKeys());
        undocumented.removeAll(fileKeys());
        assertEquals(java.util.Set.of(), undocumented, "keys read but not documented in agents.properties");
    }
}
