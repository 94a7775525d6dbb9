package org.visitortracker.core.geometry;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.visitortracker.mot.MotFile;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Properties;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class CalibrationTest {

    @Test
    void operatorPointsAreFitted() {
        Properties p = new Properties();
        p.setProperty("point.1", "0, 0, 0, 0");
        p.setProperty("point.2", "100, 0, 2, 0");
        p.setProperty("point.3", "100, 100, 2, 3");
        p.setProperty("point.4", "0,100,0,3");
        p.setProperty("person.heightMetres", "1.8");
        p.setProperty("region", "0, 0, 1, 0, 1, 1, 0, 1");
        Calibration c = Calibration.parse(p, "test");
        Point2 g = c.homography().toGround(50, 50);
        assertEquals(1, g.x(), 1e-9);
        assertEquals(1.8, c.personSize().heightMetres());
        assertEquals(Calibration.DEFAULT_WIDTH_M, c.personSize().widthMetres());
        assertTrue(c.inRegion(25, 25));    // ground (0.5, 0.75)
        assertFalse(c.inRegion(75, 75));   // ground (1.5, 2.25)
    }

    @Test
    void badFilesSayWhatIsWrong() {
        Properties p = new Properties();
        p.setProperty("point.1", "0, 0, 0, 0");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Calibration.parse(p, "cam.properties"));
        assertTrue(e.getMessage().contains("at least 4"), e.getMessage());
        p.setProperty("homography", "1, 2, 3");
        e = assertThrows(IllegalArgumentException.class, () -> Calibration.parse(p, "cam.properties"));
        assertTrue(e.getMessage().startsWith("cam.properties: homography"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Calibration.load(Path.of("no/such/file.properties")));
    }

    @Test
    void committedPets09CalibrationMatchesTheGroundTruth() throws Exception {
        Path file = Path.of(System.getProperty("project.basedir", "."), "data/calibration/PETS09-S2L1.properties");
        Path gt = Path.of(System.getProperty("mot.root", "../shared/mot15/train"), "PETS09-S2L1/gt/gt.txt");
        Assumptions.assumeTrue(Files.exists(file) && Files.exists(gt), "PETS09 calibration or gt absent");
        Calibration c = Calibration.load(file);
        GroundTruthCalibration.Fit f = GroundTruthCalibration.fit(MotFile.read(gt));
        assertTrue(f.rmsGroundMetres() < 0.1, "rms " + f.rmsGroundMetres());
        assertTrue(f.medianHeightError() < 0.1, "median height error " + f.medianHeightError());
        // the committed file is what the tool writes today
        Point2 a = c.homography().toGround(400, 300), b = f.calibration().homography().toGround(400, 300);
        assertEquals(b.x(), a.x(), 1e-3);
        assertEquals(b.y(), a.y(), 1e-3);
        assertEquals(f.calibration().personSize().heightMetres(), c.personSize().heightMetres(), 1e-3);
    }
}
