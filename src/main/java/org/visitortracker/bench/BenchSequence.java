package org.visitortracker.bench;

import org.visitortracker.mot.SeqInfo;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;

/**
 * One MOTChallenge sequence folder ({@code <root>/<SEQ>/seqinfo.ini}, {@code det/det.txt}, {@code gt/gt.txt},
 * {@code img1/} or a video). {@code detections}, {@code groundTruth} and {@code frames} are null when absent.
 * {@code frames} is an image folder or a video file, as {@code FrameReaders} opens it.
 */
public record BenchSequence(String name, Path dir, SeqInfo info, Path seqinfo, Path detections, Path groundTruth,
                            String frames) {

    public boolean hasFrames() { return frames != null; }

    public boolean hasDetections() { return detections != null; }

    public boolean hasGroundTruth() { return groundTruth != null; }

    private static final List<String> VIDEO_EXT = List.of(".avi", ".mp4", ".mkv", ".mov", ".webm");

    /**
     * The sequences under {@code root} (folders with a seqinfo.ini), sorted by name, or only those named.
     * {@code videos} maps a sequence name to a video standing in for its missing {@code img1/}
     * (PETS09-S2L1 to the demo video): used only when the folder has neither images nor a video of its own.
     */
    public static List<BenchSequence> discover(Path root, List<String> names, Map<String, String> videos) {
        if (!Files.isDirectory(root)) {
            throw new IllegalArgumentException("MOT root " + root + " is not a folder (pass -Dmot.root=<MOT15>/train)");
        }
        TreeMap<String, Path> found = new TreeMap<>();
        try (Stream<Path> s = Files.list(root)) {
            s.filter(d -> Files.isRegularFile(d.resolve("seqinfo.ini"))).forEach(d -> found.put(d.getFileName().toString(), d));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + root + ": " + e.getMessage(), e);
        }
        List<String> wanted = names.isEmpty() ? new ArrayList<>(found.keySet()) : names;
        List<BenchSequence> out = new ArrayList<>();
        for (String n : wanted) {
            Path d = found.get(n);
            if (d == null) {
                throw new IllegalArgumentException("sequence " + n + " not found under " + root
                        + " (a folder with seqinfo.ini); there are: " + String.join(", ", found.keySet()));
            }
            out.add(of(d, videos.get(n)));
        }
        return out;
    }

    static BenchSequence of(Path dir, String standInVideo) {
        Path ini = dir.resolve("seqinfo.ini");
        SeqInfo info = SeqInfo.read(ini);
        String name = dir.getFileName().toString();
        Path det = dir.resolve("det").resolve("det.txt");
        Path gt = dir.resolve("gt").resolve("gt.txt");
        String frames = frames(dir, info, standInVideo);
        return new BenchSequence(name, dir, info, ini, Files.isRegularFile(det) ? det : null,
                Files.isRegularFile(gt) ? gt : null, frames);
    }

    private static String frames(Path dir, SeqInfo info, String standInVideo) {
        Path img = dir.resolve(info.imageDir());
        if (Files.isDirectory(img) && hasImages(img)) return img.toString();
        try (Stream<Path> s = Files.list(dir)) {
            Path video = s.filter(Files::isRegularFile).filter(p -> isVideo(p.getFileName().toString())).sorted()
                    .findFirst().orElse(null);
            if (video != null) return video.toString();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list " + dir + ": " + e.getMessage(), e);
        }
        if (standInVideo != null && Files.isRegularFile(Path.of(standInVideo))) return standInVideo;
        return null;
    }

    private static boolean hasImages(Path img) {
        try (Stream<Path> s = Files.list(img)) {
            return s.anyMatch(p -> {
                String f = p.getFileName().toString().toLowerCase(Locale.ROOT);
                return f.endsWith(".jpg") || f.endsWith(".jpeg") || f.endsWith(".png") || f.endsWith(".bmp");
            });
        } catch (IOException e) {
            return false;
        }
    }

    static boolean isVideo(String fileName) {
        String f = fileName.toLowerCase(Locale.ROOT);
        return VIDEO_EXT.stream().anyMatch(f::endsWith);
    }
}
