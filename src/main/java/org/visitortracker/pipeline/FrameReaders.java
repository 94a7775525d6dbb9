package org.visitortracker.pipeline;

import org.opencv.core.Mat;
import org.visitortracker.core.detect.FrameSource;
import org.visitortracker.core.detect.FrameSourceConfig;

/**
 * The motion-detection agent's frames: a video file, an image folder or a camera URL, read by
 * {@link FrameSource} (reconnects with backoff, passwords kept out of messages).
 */
public final class FrameReaders {
    private FrameReaders() {}

    public static boolean isUrl(String source) {
        return source.matches("^[a-zA-Z][a-zA-Z0-9+.-]*://.*");
    }

    /** What a source is, probed once at start: frame rate (0 if unknown) and size, for the rest of the pipeline. */
    public record Probe(double fps, int width, int height, long frames) {}

    public static Probe probe(String source, FrameSourceConfig cfg) {
        try (FrameSource s = FrameSource.open(source, cfg)) {
            return new Probe(s.frameRate(), s.width(), s.height(), s.length());
        }
    }

    public static Stages.FrameReader open(String source, FrameSourceConfig cfg) {
        FrameSource s = FrameSource.open(source, cfg);
        return new Stages.FrameReader() {
            @Override public boolean next(Mat into) { return s.read(into); }
            @Override public int reconnects() { return s.reconnects(); }
            @Override public void close() { s.close(); }
        };
    }
}
