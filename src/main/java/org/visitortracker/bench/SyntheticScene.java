package org.visitortracker.bench;

import org.visitortracker.core.model.BoundingBox;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * A synthetic MOTChallenge sequence for the running-time experiment: {@code objects} pedestrian-sized boxes
 * moving at constant velocity for {@code frames} frames, bouncing off the image border so the count stays
 * fixed, observed with Gaussian box noise (det.txt) next to their true boxes (gt.txt). Every object is seen
 * in every frame: the experiment measures cost per object, not detection.
 *
 * <p>The image grows with the count so the crowd density stays that of a busy square (one object per
 * {@value #AREA_PER_OBJECT} px² on average); a fixed image would turn 700 objects into a solid wall of
 * overlapping boxes that no tracker sees in a cultural place.
 */
public final class SyntheticScene {
    public static final int AREA_PER_OBJECT = 160 * 160;
    public static final double FRAME_RATE = 10;
    /** Standard deviation of the detection noise on x, y, width and height, in pixels. */
    public static final double NOISE_PX = 1.0;

    private final int objects, frames, width, height;
    private final long seed;
    /** truth[f][i]: box of object i (id i + 1) in frame f + 1. */
    private final BoundingBox[][] truth;
    private final BoundingBox[][] detected;
    private final double[][] score;

    private SyntheticScene(int objects, int frames, long seed, int width, int height, BoundingBox[][] truth,
                           BoundingBox[][] detected, double[][] score) {
        this.objects = objects;
        this.frames = frames;
        this.seed = seed;
        this.width = width;
        this.height = height;
        this.truth = truth;
        this.detected = detected;
        this.score = score;
    }

    public static SyntheticScene generate(int objects, int frames, long seed) {
        if (objects < 1) throw new IllegalArgumentException("objects must be >= 1");
        if (frames < 1) throw new IllegalArgumentException("frames must be >= 1");
        int w = (int) Math.max(640, Math.round(Math.sqrt(objects * (double) AREA_PER_OBJECT * 16 / 9)));
        int h = (int) Math.round(w * 9 / 16.0);
        Random rnd = new Random(seed);
        double[] x = new double[objects], y = new double[objects], vx = new double[objects], vy = new double[objects];
        double[] bw = new double[objects], bh = new double[objects];
        for (int i = 0; i < objects; i++) {
            bw[i] = 24 + 16 * rnd.nextDouble();
            bh[i] = bw[i] * (2.2 + 0.6 * rnd.nextDouble());
            x[i] = rnd.nextDouble() * (w - bw[i]);
            y[i] = rnd.nextDouble() * (h - bh[i]);
            double speed = 0.5 + 2.5 * rnd.nextDouble(); // px per frame: a walk at 10 fps
            double dir = 2 * Math.PI * rnd.nextDouble();
            vx[i] = speed * Math.cos(dir);
            vy[i] = speed * Math.sin(dir);
        }
        BoundingBox[][] truth = new BoundingBox[frames][objects];
        BoundingBox[][] det = new BoundingBox[frames][objects];
        double[][] score = new double[frames][objects];
        for (int f = 0; f < frames; f++) {
            for (int i = 0; i < objects; i++) {
                if (f > 0) {
                    x[i] += vx[i];
                    y[i] += vy[i];
                    if (x[i] < 0 || x[i] + bw[i] > w) {
                        vx[i] = -vx[i];
                        x[i] = Math.max(0, Math.min(w - bw[i], x[i]));
                    }
                    if (y[i] < 0 || y[i] + bh[i] > h) {
                        vy[i] = -vy[i];
                        y[i] = Math.max(0, Math.min(h - bh[i], y[i]));
                    }
                }
                truth[f][i] = new BoundingBox(x[i], y[i], bw[i], bh[i]);
                det[f][i] = new BoundingBox(x[i] + NOISE_PX * rnd.nextGaussian(), y[i] + NOISE_PX * rnd.nextGaussian(),
                        Math.max(2, bw[i] + NOISE_PX * rnd.nextGaussian()), Math.max(2, bh[i] + NOISE_PX * rnd.nextGaussian()));
                score[f][i] = 0.7 + 0.3 * rnd.nextDouble();
            }
        }
        return new SyntheticScene(objects, frames, seed, w, h, truth, det, score);
    }

    public int objects() { return objects; }
    public int frames() { return frames; }
    public int width() { return width; }
    public int height() { return height; }
    public long seed() { return seed; }
    public String name() { return "SYN-N" + objects; }

    /** True box of object {@code id} (1-based) in {@code frame} (1-based). */
    public BoundingBox truth(int frame, int id) { return truth[frame - 1][id - 1]; }

    /** Detected (noisy) box of object {@code id} in {@code frame}. */
    public BoundingBox detection(int frame, int id) { return detected[frame - 1][id - 1]; }

    /** det.txt lines: {@code frame,-1,x,y,w,h,score,-1,-1,-1}, frame by frame. */
    public List<String> detLines() {
        List<String> l = new ArrayList<>(frames * objects);
        for (int f = 0; f < frames; f++) {
            for (int i = 0; i < objects; i++) l.add(line(f + 1, -1, detected[f][i], score[f][i]));
        }
        return l;
    }

    /** gt.txt lines: {@code frame,id,x,y,w,h,1,-1,-1,-1}. */
    public List<String> gtLines() {
        List<String> l = new ArrayList<>(frames * objects);
        for (int f = 0; f < frames; f++) {
            for (int i = 0; i < objects; i++) l.add(line(f + 1, i + 1, truth[f][i], 1));
        }
        return l;
    }

    private static String line(int frame, int id, BoundingBox b, double conf) {
        return String.format(Locale.ROOT, "%d,%d,%.2f,%.2f,%.2f,%.2f,%.4f,-1,-1,-1", frame, id, b.x(), b.y(), b.width(), b.height(), conf);
    }

    public String seqinfo() {
        return "[Sequence]\nname=" + name() + "\nimDir=img1\nframeRate=" + (int) FRAME_RATE + "\nseqLength=" + frames
                + "\nimWidth=" + width + "\nimHeight=" + height + "\nimExt=.jpg\n";
    }

    /** Writes {@code dir/seqinfo.ini}, {@code dir/det/det.txt} and {@code dir/gt/gt.txt} (MOTChallenge layout). */
    public void write(Path dir) {
        try {
            Files.createDirectories(dir.resolve("det"));
            Files.createDirectories(dir.resolve("gt"));
            Files.writeString(dir.resolve("seqinfo.ini"), seqinfo(), StandardCharsets.UTF_8);
            writeLines(dir.resolve("det").resolve("det.txt"), detLines());
            writeLines(dir.resolve("gt").resolve("gt.txt"), gtLines());
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the synthetic scene in " + dir + ": " + e.getMessage(), e);
        }
    }

    private static void writeLines(Path file, List<String> lines) throws IOException {
        try (BufferedWriter out = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            for (String s : lines) {
                out.write(s);
                out.write('\n');
            }
        }
    }
}
