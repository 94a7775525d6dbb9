package org.visitortracker.cli;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;
import org.visitortracker.pipeline.ConfiguredPipeline;
import org.visitortracker.pipeline.RunSpec;
import picocli.CommandLine.Option;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

/** What to track and with which configuration: shared by {@code run} and {@code join}, which must describe the same run. */
final class RunOptions {
    static final String DEMO_VIDEO = "data/vtest.avi";
    /** The demo video's true frame rate and size (PETS09-S2L1); its AVI header claims 10 fps. */
    static final String DEMO_SEQINFO = "data/vtest.seqinfo.ini";

    @Option(names = "--source", paramLabel = "FILE|DIR|URL",
            description = "Video file, image folder (sorted by name) or camera URL (HTTP MJPEG, RTSP). Default: the demo video " + DEMO_VIDEO + ".")
    String source;

    @Option(names = "--config", paramLabel = "FILE", description = "Configuration. Default: ./agents.properties when present.")
    Path config;

    @Option(names = "--set", paramLabel = "KEY=VALUE", description = "Override one configuration key (repeatable).")
    Map<String, String> overrides = new LinkedHashMap<>();

    @Option(names = "--detections", paramLabel = "det.txt", description = "MOTChallenge detections replace background subtraction.")
    Path detections;

    @Option(names = "--seqinfo", paramLabel = "seqinfo.ini", description = "Frame rate, size and length (needed with --detections and no --source).")
    Path seqinfo;

    @Option(names = "--sequence-name", paramLabel = "NAME", description = "Name of the results file <NAME>.txt. Default: the source's base name.")
    String sequenceName;

    @Option(names = "--max-frames", paramLabel = "N", description = "Stop after N frames.")
    int maxFrames;

    /** The source to read: the demo video when neither a source nor detections are given. */
    String effectiveSource() {
        if (source != null || detections != null) return source;
        if (!Files.isRegularFile(Path.of(DEMO_VIDEO))) {
            throw new IllegalArgumentException("demo video " + DEMO_VIDEO + " is missing: run bin/setup");
        }
        return DEMO_VIDEO;
    }

    Settings settings() {
        Path file = config;
        if (file == null && Files.isRegularFile(Path.of("agents.properties"))) file = Path.of("agents.properties");
        if (file != null && !Files.isRegularFile(file)) throw new IllegalArgumentException("config file not found: " + file);
        Settings s = file == null ? Settings.empty() : Settings.load(file);
        for (Map.Entry<String, String> e : overrides.entrySet()) s = s.with(e.getKey(), e.getValue());
        return s;
    }

    ConfiguredPipeline pipeline(Settings s) {
        if (maxFrames < 0) throw new IllegalArgumentException("--max-frames must be >= 0");
        String src = effectiveSource();
        Path info = seqinfo;
        if (info == null && DEMO_VIDEO.equals(src) && Files.isRegularFile(Path.of(DEMO_SEQINFO))) info = Path.of(DEMO_SEQINFO);
        return new ConfiguredPipeline(new RunSpec(src, detections, info, sequenceName, maxFrames), s);
    }

    /** After every component read its keys: a key nobody read is a typo. */
    static void rejectUnknownKeys(Settings s) {
        if (!s.unknownKeys().isEmpty()) {
            throw new ConfigException(s.unknownKeys().iterator().next(), "unknown key (agents.properties lists the keys there are)");
        }
    }
}
