package org.visitortracker.core.detect;

import org.visitortracker.config.ConfigException;
import org.visitortracker.config.Settings;

/**
 * How {@link FrameSource} treats a camera that drops ({@code detector.source.*} keys, documented in
 * docs/detection.md; not in agents.properties, since the pipeline reads frames through its own readers).
 *
 * @param reconnectInitialMillis wait before the first reconnect; doubled after each failed attempt
 * @param reconnectMaxMillis     longest wait between two attempts
 * @param maxReconnects          attempts in a row before the source gives up (0 = never give up)
 * @param folderFrameRate        frame rate of an image folder without a seqinfo.ini next to it
 */
public record FrameSourceConfig(long reconnectInitialMillis, long reconnectMaxMillis, int maxReconnects, double folderFrameRate) {

    public static final String PREFIX = "detector.source.";

    public FrameSourceConfig {
        if (reconnectInitialMillis < 1 || reconnectInitialMillis > 600_000) {
            throw new ConfigException(PREFIX + "reconnectInitialMillis", reconnectInitialMillis + " is out of range; allowed 1 to 600000");
        }
        if (reconnectMaxMillis < reconnectInitialMillis || reconnectMaxMillis > 3_600_000) {
            throw new ConfigException(PREFIX + "reconnectMaxMillis", reconnectMaxMillis + " is out of range; allowed "
                    + reconnectInitialMillis + " (the initial wait) to 3600000");
        }
        if (maxReconnects < 0) throw new ConfigException(PREFIX + "maxReconnects", maxReconnects + " is out of range; allowed 0 (forever) to " + Integer.MAX_VALUE);
        if (!(folderFrameRate > 0 && folderFrameRate <= 1000)) {
            throw new ConfigException(PREFIX + "folderFrameRate", folderFrameRate + " is out of range; allowed above 0 up to 1000");
        }
    }

    public static FrameSourceConfig defaults() {
        return from(Settings.empty());
    }

    public static FrameSourceConfig from(Settings s) {
        return new FrameSourceConfig(
                s.getInt(PREFIX + "reconnectInitialMillis", 500, 1, 600_000),
                s.getInt(PREFIX + "reconnectMaxMillis", 10_000, 1, 3_600_000),
                s.getInt(PREFIX + "maxReconnects", 0, 0, Integer.MAX_VALUE),
                s.getDouble(PREFIX + "folderFrameRate", 25, 0, 1000));
    }
}
