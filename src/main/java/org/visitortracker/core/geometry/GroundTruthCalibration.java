package org.visitortracker.core.geometry;

import org.visitortracker.core.model.BoundingBox;
import org.visitortracker.mot.MotFile;
import org.visitortracker.mot.MotRow;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

/**
 * Tool: fits a {@link Calibration} from a MOTChallenge gt.txt that carries ground-plane world coordinates
 * (columns 8 and 9, e.g. PETS09-S2L1) against the boxes' foot points, and writes it as a properties file.
 * This uses ground-truth annotations, so it stands in for what a site operator does by measuring 4 or more
 * ground points; the resulting file says so in its {@code source} line.
 * <p>Usage: {@code GroundTruthCalibration <gt.txt> <out.properties>}
 */
public final class GroundTruthCalibration {
    private GroundTruthCalibration() {}

    /** Slack around the annotated area: half a stride, so people stepping on its edge are still counted. */
    static final double REGION_MARGIN_M = 0.5;

    public record Fit(Calibration calibration, double rmsGroundMetres, double medianHeightError, double medianWidthError, int samples) {}

    public static Fit fit(List<MotRow> rows) {
        List<Point2> img = new ArrayList<>(), gnd = new ArrayList<>();
        List<BoundingBox> boxes = new ArrayList<>();
        for (MotRow r : rows) {
            if (r.conf() == 0 || (r.x() == -1 && r.y() == -1)) continue;
            img.add(new Point2(r.box().footX(), r.box().footY()));
            gnd.add(new Point2(r.x(), r.y()));
            boxes.add(r.box());
        }
        Homography h = Homography.fit(img, gnd);
        double minX = Double.MAX_VALUE, maxX = -Double.MAX_VALUE, minY = Double.MAX_VALUE, maxY = -Double.MAX_VALUE;
        for (Point2 g : gnd) {
            minX = Math.min(minX, g.x()); maxX = Math.max(maxX, g.x());
            minY = Math.min(minY, g.y()); maxY = Math.max(maxY, g.y());
        }
        double m = REGION_MARGIN_M;
        GroundRegion region = new GroundRegion(List.of(new Point2(minX - m, minY - m), new Point2(maxX + m, minY - m),
                new Point2(maxX + m, maxY + m), new Point2(minX - m, maxY + m)));
        PersonSizeModel size = PersonSizeModel.fit(h, boxes);
        double[] he = new double[boxes.size()], we = new double[boxes.size()];
        for (int i = 0; i < boxes.size(); i++) {
            BoundingBox b = boxes.get(i);
            he[i] = Math.abs(size.expectedHeight(b.footX(), b.footY()) / b.height() - 1);
            we[i] = Math.abs(size.expectedWidth(b.footX(), b.footY()) / b.width() - 1);
        }
        Arrays.sort(he);
        Arrays.sort(we);
        return new Fit(new Calibration(h, size, region, "fitted"), h.rmsGroundError(img, gnd), he[he.length / 2], we[we.length / 2], boxes.size());
    }

    public static String toProperties(Fit f, String gtName) {
        Calibration c = f.calibration();
        return String.format(Locale.ROOT, """
                # Ground-plane calibration written by org.visitortracker.core.geometry.GroundTruthCalibration.
                # Fitted from GROUND-TRUTH world coordinates (gt.txt columns 8,9, metres) against box foot points
                # (bottom centre) of %s: %d boxes. A site operator would instead list 4+ measured
                # 'point.N = u, v, x, y' pairs (image pixels, ground metres); see Calibration.
                # Fit quality: rms ground error %.3f m; median |expected/annotated - 1| height %.3f, width %.3f.
                source = gt world coordinates of %s
                # image -> ground, row major, h33 = 1
                homography = %s
                # effective person box size in ground metres across the line of sight (medians over the gt boxes)
                person.heightMetres = %.4f
                person.widthMetres = %.4f
                # monitored area (ground metres): the extent of the annotated (conf 1) gt positions plus %.1f m;
                # the gt marks people beyond it as 'ignore' (conf 0), so it is the benchmark's area of interest
                region = %s
                """, gtName, f.samples(), f.rmsGroundMetres(), f.medianHeightError(), f.medianWidthError(), gtName,
                c.homography().format(), c.personSize().heightMetres(), c.personSize().widthMetres(), REGION_MARGIN_M, formatRegion(c.region()));
    }

    static String formatRegion(GroundRegion r) {
        StringBuilder sb = new StringBuilder();
        for (Point2 p : r.polygon()) {
            if (sb.length() > 0) sb.append(", ");
            sb.append(String.format(Locale.ROOT, "%.3f, %.3f", p.x(), p.y()));
        }
        return sb.toString();
    }

    public static void main(String[] args) {
        if (args.length != 2) {
            System.err.println("usage: GroundTruthCalibration <gt.txt> <out.properties>");
            System.exit(2);
        }
        Path gt = Path.of(args[0]);
        Fit f = fit(MotFile.read(gt));
        Path seqDir = gt.toAbsolutePath().getParent().getParent();
        String text = toProperties(f, "MOT15 " + seqDir.getFileName());
        try {
            Path out = Path.of(args[1]);
            if (out.getParent() != null) Files.createDirectories(out.getParent());
            Files.writeString(out, text);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        System.out.print(text);
    }
}
