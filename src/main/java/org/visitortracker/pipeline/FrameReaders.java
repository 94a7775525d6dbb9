package org.visitortracker.pipeline;

import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;
import org.visitortracker.cv.OpenCv;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;

/**
 * Frame readers for the three sources of the motion-detection agent: a video file, a folder of images
 * (MOTChallenge {@code img1/}, sorted by name) and a camera URL (HTTP MJPEG, RTSP) through OpenCV's FFmpeg
 * backend. A camera that drops is reopened with exponential backoff; each reopen counts as a reconnect.
 */
public final class FrameReaders {
    private FrameReaders() {}

    public static boolean isUrl(String source) {
        String s = source.toLowerCase(Locale.ROOT);
        return s.startsWith("rtsp://") || s.startsWith("http://") || s.startsWith("https://") || s.startsWith("rtmp://");
    }

    /** What a source is, probed once at start: frame rate and size, for the rest of the pipeline. */
    public record Probe(double fps, int width, int height, int frames) {}

    public static Probe probe(String source) {
        OpenCv.load();
        if (!isUrl(source) && Files.isDirectory(Path.of(source))) {
            List<Path> images = images(Path.of(source));
            Mat first = Imgcodecs.imread(images.get(0).toString());
            if (first.empty()) throw new IllegalArgumentException("cannot read image " + images.get(0));
            return new Probe(Double.NaN, first.cols(), first.rows(), images.size());
        }
        if (!isUrl(source) && !Files.isRegularFile(Path.of(source))) {
            throw new IllegalArgumentException("source not found: " + source);
        }
        VideoCapture cap = new VideoCapture(source, Videoio.CAP_FFMPEG);
        try {
            if (!cap.isOpened()) throw new IllegalArgumentException("cannot open source " + source + " (not a video OpenCV's FFmpeg backend reads)");
            return new Probe(cap.get(Videoio.CAP_PROP_FPS), (int) cap.get(Videoio.CAP_PROP_FRAME_WIDTH),
                    (int) cap.get(Videoio.CAP_PROP_FRAME_HEIGHT), (int) cap.get(Videoio.CAP_PROP_FRAME_COUNT));
        } finally {
            cap.release();
        }
    }

    public static Stages.FrameReader open(String source, int maxReconnects, long firstBackoffMillis) {
        OpenCv.load();
        if (isUrl(source)) return new Camera(source, maxReconnects, firstBackoffMillis);
        Path p = Path.of(source);
        if (Files.isDirectory(p)) return new Folder(images(p));
        return new Video(source);
    }

    static List<Path> images(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            List<Path> l = s.filter(f -> {
                String n = f.getFileName().toString().toLowerCase(Locale.ROOT);
                return n.endsWith(".jpg") || n.endsWith(".jpeg") || n.endsWith(".png") || n.endsWith(".bmp");
            }).sorted().toList();
            if (l.isEmpty()) throw new IllegalArgumentException("no images (.jpg, .png, .bmp) in folder " + dir);
            return l;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + dir + ": " + e.getMessage(), e);
        }
    }

    private static final class Video implements Stages.FrameReader {
        private final VideoCapture cap;

        Video(String file) {
            cap = new VideoCapture(file, Videoio.CAP_FFMPEG);
            if (!cap.isOpened()) throw new IllegalArgumentException("cannot open video " + file);
        }

        @Override public boolean next(Mat into) { return cap.read(into) && !into.empty(); }
        @Override public int reconnects() { return 0; }
        @Override public void close() { cap.release(); }
    }

    private static final class Folder implements Stages.FrameReader {
        private final List<Path> images;
        private int next;

        Folder(List<Path> images) { this.images = images; }

        @Override
        public boolean next(Mat into) {
            if (next >= images.size()) return false;
            Path p = images.get(next++);
            Mat m = Imgcodecs.imread(p.toString(), Imgcodecs.IMREAD_COLOR);
            if (m.empty()) throw new IllegalArgumentException("cannot read image " + p);
            m.copyTo(into);
            return true;
        }

        @Override public int reconnects() { return 0; }
        @Override public void close() {}
    }

    /** A live camera: a failed read is a dropped connection, retried with backoff; the stream ends after {@code maxReconnects} failures in a row. */
    private static final class Camera implements Stages.FrameReader {
        private final String url;
        private final int maxReconnects;
        private final long firstBackoff;
        private VideoCapture cap;
        private int reconnects;

        Camera(String url, int maxReconnects, long firstBackoffMillis) {
            this.url = url;
            this.maxReconnects = maxReconnects;
            this.firstBackoff = firstBackoffMillis;
            cap = new VideoCapture(url, Videoio.CAP_FFMPEG);
            if (!cap.isOpened()) {
                cap.release();
                throw new IllegalArgumentException("cannot open camera " + url);
            }
        }

        @Override
        public boolean next(Mat into) {
            long backoff = firstBackoff;
            for (int failures = 0; ; failures++) {
                if (cap != null && cap.read(into) && !into.empty()) return true;
                if (failures >= maxReconnects) return false;
                if (cap != null) cap.release();
                try {
                    Thread.sleep(backoff); // the reader's own thread waits for the camera, never an agent's
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return false;
                }
                backoff = Math.min(backoff * 2, 30_000);
                cap = new VideoCapture(url, Videoio.CAP_FFMPEG);
                reconnects++;
                if (!cap.isOpened()) {
                    cap.release();
                    cap = null;
                }
            }
        }

        @Override public int reconnects() { return reconnects; }
        @Override public void close() { if (cap != null) cap.release(); }
    }
}
