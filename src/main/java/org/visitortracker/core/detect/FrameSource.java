package org.visitortracker.core.detect;

import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;
import org.visitortracker.cv.OpenCv;
import org.visitortracker.mot.SeqInfo;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.stream.Stream;

/**
 * The motion agent's input: frames of a video file, of an image folder (MOTChallenge {@code img1/}, files
 * sorted by name) or of a camera URL (HTTP MJPEG, RTSP, ... through FFmpeg). A camera that drops is
 * reopened with exponential backoff and the reconnects counted. Reading blocks the caller's thread
 * (also while waiting to reconnect): run it on a thread of its own. Not thread safe.
 */
public final class FrameSource implements AutoCloseable {
    public enum Kind { FILE, FOLDER, CAMERA }

    /** Waiting between reconnects; tests pass one that does not sleep. */
    @FunctionalInterface
    public interface Sleeper {
        void sleep(long millis) throws InterruptedException;
    }

    private static final Set<String> IMAGE_EXT = Set.of(".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".ppm", ".pgm", ".webp");

    private final String spec;
    private final Kind kind;
    private final FrameSourceConfig cfg;
    private final Sleeper sleeper;
    private VideoCapture cap;
    private final List<Path> images;
    private int next;
    private double fps;
    private int width, height;
    private int reconnects;
    private long framesRead;

    /**
     * Opens a source: a URL with a scheme ({@code rtsp://}, {@code http://}, ...) is a camera, a directory is an
     * image folder, anything else a video file.
     *
     * @throws IllegalArgumentException (one line) when the source is missing or cannot be read
     */
    public static FrameSource open(String spec, FrameSourceConfig cfg) {
        return open(spec, cfg, Thread::sleep);
    }

    public static FrameSource open(String spec, FrameSourceConfig cfg, Sleeper sleeper) {
        if (spec == null || spec.isBlank()) throw new IllegalArgumentException("no video source given");
        Kind kind;
        if (spec.matches("^[a-zA-Z][a-zA-Z0-9+.-]*://.*")) kind = Kind.CAMERA;
        else if (Files.isDirectory(Path.of(spec))) kind = Kind.FOLDER;
        else kind = Kind.FILE;
        return new FrameSource(spec, kind, cfg, sleeper);
    }

    FrameSource(String spec, Kind kind, FrameSourceConfig cfg, Sleeper sleeper) {
        OpenCv.load();
        this.spec = spec;
        this.kind = kind;
        this.cfg = cfg;
        this.sleeper = sleeper;
        switch (kind) {
            case FOLDER -> {
                images = listImages(Path.of(spec));
                Mat first = Imgcodecs.imread(images.get(0).toString(), Imgcodecs.IMREAD_COLOR);
                if (first.empty()) throw new IllegalArgumentException("cannot read image " + images.get(0));
                width = first.cols();
                height = first.rows();
                first.release();
                fps = folderFrameRate(Path.of(spec));
            }
            case FILE -> {
                images = null;
                Path p = Path.of(spec);
                if (!Files.isRegularFile(p)) throw new IllegalArgumentException("video file not found: " + spec);
                if (!Files.isReadable(p)) throw new IllegalArgumentException("video file not readable: " + spec);
                cap = new VideoCapture(spec, Videoio.CAP_FFMPEG);
                if (!cap.isOpened()) throw new IllegalArgumentException("cannot decode video file " + spec + " (not a video FFmpeg reads?)");
                readProperties();
            }
            case CAMERA -> {
                images = null;
                cap = new VideoCapture(spec, Videoio.CAP_FFMPEG);
                if (!cap.isOpened()) throw new IllegalArgumentException("cannot open camera " + redact(spec) + " (unreachable, or not a stream FFmpeg reads)");
                readProperties();
            }
            default -> throw new IllegalStateException();
        }
    }

    private void readProperties() {
        fps = cap.get(Videoio.CAP_PROP_FPS);
        width = (int) cap.get(Videoio.CAP_PROP_FRAME_WIDTH);
        height = (int) cap.get(Videoio.CAP_PROP_FRAME_HEIGHT);
    }

    private static List<Path> listImages(Path dir) {
        List<Path> files;
        try (Stream<Path> s = Files.list(dir)) {
            files = s.filter(Files::isRegularFile).filter(p -> {
                String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
                int dot = n.lastIndexOf('.');
                return dot >= 0 && IMAGE_EXT.contains(n.substring(dot));
            }).sorted().toList();
        } catch (IOException e) {
            throw new IllegalArgumentException("cannot list image folder " + dir + ": " + e.getMessage());
        }
        if (files.isEmpty()) throw new IllegalArgumentException("no images (" + String.join(", ", IMAGE_EXT.stream().sorted().toList()) + ") in folder " + dir);
        return files;
    }

    private double folderFrameRate(Path dir) {
        // MOTChallenge: <SEQ>/img1/ with <SEQ>/seqinfo.ini
        Path parent = dir.toAbsolutePath().getParent();
        if (parent != null && Files.isRegularFile(parent.resolve("seqinfo.ini"))) {
            try {
                return SeqInfo.read(parent.resolve("seqinfo.ini")).frameRate();
            } catch (IllegalArgumentException | UncheckedIOException e) {
                return cfg.folderFrameRate();
            }
        }
        return cfg.folderFrameRate();
    }

    /**
     * Reads the next frame into {@code into} (8-bit BGR). Returns false at the end of a file or folder, and
     * for a camera only after {@code maxReconnects} failed attempts in a row (never with 0).
     *
     * @throws IllegalArgumentException when an image of a folder cannot be decoded
     */
    public boolean read(Mat into) {
        if (kind == Kind.FOLDER) {
            if (next >= images.size()) return false;
            Path p = images.get(next++);
            Mat m = Imgcodecs.imread(p.toString(), Imgcodecs.IMREAD_COLOR);
            if (m.empty()) throw new IllegalArgumentException("cannot read image " + p);
            m.copyTo(into);
            m.release();
            framesRead++;
            return true;
        }
        if (cap.read(into) && !into.empty()) {
            framesRead++;
            return true;
        }
        if (kind == Kind.FILE) return false;
        return reconnect() && read(into);
    }

    /** Reopens the camera with exponential backoff; false if it gave up. */
    private boolean reconnect() {
        long wait = cfg.reconnectInitialMillis();
        for (int attempt = 1; cfg.maxReconnects() == 0 || attempt <= cfg.maxReconnects(); attempt++) {
            cap.release();
            try {
                sleeper.sleep(wait);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return false;
            }
            reconnects++;
            cap = new VideoCapture(spec, Videoio.CAP_FFMPEG);
            if (cap.isOpened()) {
                // a stream that opens but yields nothing is still down
                if (cap.grab()) {
                    readProperties();
                    return true;
                }
            }
            wait = Math.min(cfg.reconnectMaxMillis(), wait * 2);
        }
        return false;
    }

    /** Frames per second the source declares (a folder: its seqinfo.ini, else the configured rate); 0 if unknown. */
    public double frameRate() { return fps; }

    public int width() { return width; }

    public int height() { return height; }

    public Kind kind() { return kind; }

    /** Successful and failed reopen attempts of a camera so far. */
    public int reconnects() { return reconnects; }

    public long framesRead() { return framesRead; }

    /** Number of frames of a folder or file, -1 for a camera or when the container does not say. */
    public long length() {
        if (kind == Kind.FOLDER) return images.size();
        if (kind == Kind.FILE) {
            double n = cap.get(Videoio.CAP_PROP_FRAME_COUNT);
            return n > 0 ? (long) n : -1;
        }
        return -1;
    }

    /** The source for messages, with any password of a camera URL hidden. */
    public String describe() {
        return kind.name().toLowerCase(Locale.ROOT) + " " + redact(spec);
    }

    static String redact(String url) {
        return url.replaceFirst("://([^/@:]+):[^/@]*@", "://$1:***@");
    }

    @Override
    public void close() {
        if (cap != null) cap.release();
    }
}
