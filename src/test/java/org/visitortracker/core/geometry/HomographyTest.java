package org.visitortracker.core.geometry;

import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class HomographyTest {
    // a camera-like image->ground map: ground y grows towards the top of the image, far rows compressed
    static final Homography CAMERA = new Homography(new double[]{0.02, 0.001, -7.5, 0.0005, -0.05, 30, 0.00001, 0.0025, 0.2});

    @Test
    void roundTripImageGroundImage() {
        Random rnd = new Random(1);
        for (int i = 0; i < 100; i++) {
            double u = rnd.nextDouble() * 768, v = 150 + rnd.nextDouble() * 420;
            Point2 g = CAMERA.toGround(u, v);
            Point2 back = CAMERA.toImage(g);
            assertEquals(u, back.x(), 1e-6);
            assertEquals(v, back.y(), 1e-6);
        }
    }

    @Test
    void fitRecoversTheMapFromExactPoints() {
        List<Point2> img = new ArrayList<>(), gnd = new ArrayList<>();
        for (double u : new double[]{50, 400, 700}) for (double v : new double[]{200, 350, 550}) {
            img.add(new Point2(u, v));
            gnd.add(CAMERA.toGround(u, v));
        }
        Homography h = Homography.fit(img, gnd);
        assertTrue(h.rmsGroundError(img, gnd) < 1e-6);
        for (double[] p : new double[][]{{100, 250}, {600, 500}, {384, 300}}) {
            Point2 a = h.toGround(p[0], p[1]), b = CAMERA.toGround(p[0], p[1]);
            assertEquals(b.x(), a.x(), 1e-6);
            assertEquals(b.y(), a.y(), 1e-6);
        }
    }

    @Test
    void fitWithNoisyPointsStaysClose() {
        Random rnd = new Random(7);
        List<Point2> img = new ArrayList<>(), gnd = new ArrayList<>();
        for (int i = 0; i < 200; i++) {
            double u = rnd.nextDouble() * 768, v = 160 + rnd.nextDouble() * 400;
            Point2 g = CAMERA.toGround(u, v);
            img.add(new Point2(u + rnd.nextGaussian(), v + rnd.nextGaussian()));
            gnd.add(g);
        }
        Homography h = Homography.fit(img, gnd);
        Point2 a = h.toGround(384, 400), b = CAMERA.toGround(384, 400);
        assertTrue(a.distance(b) < 0.1, "fitted map off by " + a.distance(b) + " m");
    }

    @Test
    void exactlyFourPointsDefineTheMap() {
        List<Point2> img = List.of(new Point2(0, 0), new Point2(100, 0), new Point2(100, 100), new Point2(0, 100));
        List<Point2> gnd = List.of(new Point2(0, 0), new Point2(2, 0), new Point2(2, 3), new Point2(0, 3));
        Homography h = Homography.fit(img, gnd);
        Point2 mid = h.toGround(50, 50);
        assertEquals(1, mid.x(), 1e-9);
        assertEquals(1.5, mid.y(), 1e-9);
        assertEquals(0.02, h.metresPerPixelHorizontal(50, 50), 1e-9);
    }

    @Test
    void rejectsTooFewOrCollinearPoints() {
        List<Point2> three = List.of(new Point2(0, 0), new Point2(1, 0), new Point2(0, 1));
        assertThrows(IllegalArgumentException.class, () -> Homography.fit(three, three));
        List<Point2> line = List.of(new Point2(0, 0), new Point2(1, 1), new Point2(2, 2), new Point2(3, 3), new Point2(4, 4));
        assertThrows(IllegalArgumentException.class, () -> Homography.fit(line, line));
        assertThrows(IllegalArgumentException.class, () -> new Homography(new double[9]));
    }

    @Test
    void personSizeFollowsTheLocalScale() {
        PersonSizeModel m = new PersonSizeModel(CAMERA, 1.7, 0.6);
        double near = m.expectedHeight(384, 550), far = m.expectedHeight(384, 200);
        assertTrue(near > far, "a person near the camera (bottom) must look taller: " + near + " vs " + far);
        assertEquals(1.7 / 0.6, m.expectedHeight(300, 400) / m.expectedWidth(300, 400), 1e-9);
        // fitting from boxes of the model's own size gives the model back
        List<org.visitortracker.core.model.BoundingBox> boxes = new ArrayList<>();
        for (double v = 200; v < 560; v += 20) boxes.add(m.expectedBox(384, v));
        PersonSizeModel fitted = PersonSizeModel.fit(CAMERA, boxes);
        assertEquals(1.7, fitted.heightMetres(), 1e-6);
        assertEquals(0.6, fitted.widthMetres(), 1e-6);
    }
}
