package org.visitortracker.core.geometry;

import java.io.IOException;
import java.io.Reader;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Properties;
import java.util.TreeMap;

/**
 * A camera's ground-plane calibration read from a small properties file. Two forms are accepted:
 * <pre>
 * # measured by the site operator: 4 or more image point (u, v pixels) = ground point (x, y metres)
 * point.1 = 100, 500, 0.0, 0.0
 * point.2 = 700, 510, 8.0, 0.0
 * ...
 * # or a fitted matrix (image -> ground, row major); points are then ignored
 * homography = h11, h12, h13, h21, h22, h23, h31, h32, h33
 * person.heightMetres = 1.7     # effective box height, see PersonSizeModel
 * person.widthMetres = 0.6
 * # optional monitored area: a ground polygon x1, y1, x2, y2, ... (metres), 3 or more corners
 * region = 0, 0, 20, 0, 20, 15, 0, 15
 * </pre>
 */
public record Calibration(Homography homography, PersonSizeModel personSize, GroundRegion region, String source) {

    /** Whether an image foot point is inside the monitored ground region (everywhere when none is set). */
    public boolean inRegion(double footX, double footY) {
        return region == null || region.contains(homography.toGround(footX, footY));
    }

    public static final double DEFAULT_HEIGHT_M = 1.7;
    public static final double DEFAULT_WIDTH_M = 0.6;

    public static Calibration load(Path file) {
        if (!Files.isRegularFile(file)) throw new IllegalArgumentException("calibration file not found: " + file);
        Properties p = new Properties();
        try (Reader r = Files.newBufferedReader(file)) {
            p.load(r);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read calibration " + file + ": " + e.getMessage(), e);
        }
        return parse(p, file.toString());
    }

    public static Calibration parse(Properties p, String where) {
        Homography h;
        String hm = p.getProperty("homography");
        if (hm != null && !hm.isBlank()) {
            double[] v = numbers(hm, where, "homography", 9);
            try {
                h = new Homography(v);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(where + ": homography: " + e.getMessage());
            }
        } else {
            TreeMap<Integer, double[]> pts = new TreeMap<>();
            for (String k : p.stringPropertyNames()) {
                if (!k.startsWith("point.")) continue;
                int idx;
                try {
                    idx = Integer.parseInt(k.substring("point.".length()));
                } catch (NumberFormatException e) {
                    throw new IllegalArgumentException(where + ": " + k + ": expected point.<number>");
                }
                pts.put(idx, numbers(p.getProperty(k), where, k, 4));
            }
            if (pts.size() < 4) {
                throw new IllegalArgumentException(where + ": needs 'homography' or at least 4 'point.N = u, v, x, y' lines, found " + pts.size());
            }
            List<Point2> img = new ArrayList<>(), gnd = new ArrayList<>();
            for (double[] v : pts.values()) {
                img.add(new Point2(v[0], v[1]));
                gnd.add(new Point2(v[2], v[3]));
            }
            try {
                h = Homography.fit(img, gnd);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(where + ": points: " + e.getMessage());
            }
        }
        double height = number(p, "person.heightMetres", DEFAULT_HEIGHT_M, where);
        double width = number(p, "person.widthMetres", DEFAULT_WIDTH_M, where);
        PersonSizeModel size;
        try {
            size = new PersonSizeModel(h, height, width);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(where + ": " + e.getMessage());
        }
        GroundRegion region = null;
        String rg = p.getProperty("region");
        if (rg != null && !rg.isBlank()) {
            int count = rg.strip().split("\\s*[,\\s]\\s*").length;
            if (count % 2 != 0 || count < 6) throw new IllegalArgumentException(where + ": region: expected 3 or more x, y pairs, got " + count + " numbers");
            double[] v = numbers(rg, where, "region", count);
            List<Point2> poly = new ArrayList<>();
            for (int i = 0; i < v.length; i += 2) poly.add(new Point2(v[i], v[i + 1]));
            region = new GroundRegion(poly);
        }
        return new Calibration(h, size, region, p.getProperty("source", where));
    }

    private static double number(Properties p, String key, double def, String where) {
        String v = p.getProperty(key);
        if (v == null || v.isBlank()) return def;
        try {
            return Double.parseDouble(v.strip());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(where + ": " + key + ": '" + v + "' is not a number");
        }
    }

    private static double[] numbers(String s, String where, String key, int n) {
        String[] f = s.strip().split("\\s*[,\\s]\\s*");
        if (f.length != n) throw new IllegalArgumentException(where + ": " + key + ": expected " + n + " numbers, got " + f.length);
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            try {
                out[i] = Double.parseDouble(f[i]);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException(where + ": " + key + ": '" + f[i] + "' is not a number");
            }
        }
        return out;
    }
}
