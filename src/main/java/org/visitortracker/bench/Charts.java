package org.visitortracker.bench;

import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogarithmicAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.category.DefaultCategoryDataset;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

import java.awt.Color;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/** The benchmark's PNG plots, drawn headless with JFreeChart. */
public final class Charts {
    static final int WIDTH = 900, HEIGHT = 560;

    /** Dark, distinct colours (Tableau 10): JFreeChart's defaults include yellow, unreadable on white. */
    static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xff7f0e), new Color(0x2ca02c), new Color(0xd62728),
            new Color(0x9467bd), new Color(0x8c564b), new Color(0xe377c2), new Color(0x7f7f7f), new Color(0xbcbd22),
            new Color(0x17becf)};

    private Charts() {}

    /** MOTA and IDF1 (%) against the similarity threshold: one line per method, sequence and figure. */
    public static void thresholdSweep(List<SweepPoint> sweep, Path png) {
        XYSeriesCollection data = new XYSeriesCollection();
        Map<String, Map<String, TreeMap<Double, RunResult>>> by = ReportWriter.sweepByMethod(sweep);
        for (var m : by.entrySet()) {
            for (var s : m.getValue().entrySet()) {
                XYSeries mota = new XYSeries(m.getKey() + " " + s.getKey() + " MOTA");
                XYSeries idf1 = new XYSeries(m.getKey() + " " + s.getKey() + " IDF1");
                for (var t : s.getValue().entrySet()) {
                    if (!t.getValue().scored()) continue;
                    mota.add(t.getKey().doubleValue(), 100 * t.getValue().metrics().mota());
                    idf1.add(t.getKey().doubleValue(), 100 * t.getValue().metrics().idf1());
                }
                if (!mota.isEmpty()) {
                    data.addSeries(mota);
                    data.addSeries(idf1);
                }
            }
        }
        JFreeChart chart = ChartFactory.createXYLineChart("Similarity-threshold sweep (paper's Table 2)",
                "tracker.similarity-threshold", "%", data, PlotOrientation.VERTICAL, true, false, false);
        XYPlot plot = chart.getXYPlot();
        plot.setRenderer(new XYLineAndShapeRenderer(true, true));
        ((NumberAxis) plot.getRangeAxis()).setAutoRangeIncludesZero(false);
        ((NumberAxis) plot.getDomainAxis()).setAutoRangeIncludesZero(false);
        save(chart, png);
    }

    /** One figure per sequence and configuration, as grouped bars. */
    public static void bars(String title, String valueLabel, Map<String, Map<String, Double>> byConfigThenSequence, Path png) {
        DefaultCategoryDataset data = new DefaultCategoryDataset();
        for (var c : byConfigThenSequence.entrySet()) {
            for (var s : c.getValue().entrySet()) data.addValue(s.getValue(), c.getKey(), s.getKey());
        }
        JFreeChart chart = ChartFactory.createBarChart(title, "sequence", valueLabel, data, PlotOrientation.VERTICAL,
                true, false, false);
        chart.getCategoryPlot().getDomainAxis().setCategoryLabelPositions(
                org.jfree.chart.axis.CategoryLabelPositions.UP_45);
        save(chart, png);
    }

    /** Milliseconds per frame against the number of objects, log-log: one line per mode. */
    public static void timing(Map<String, TreeMap<Integer, Double>> msPerFrameByMode, Path png) {
        XYSeriesCollection data = new XYSeriesCollection();
        for (var m : msPerFrameByMode.entrySet()) {
            XYSeries s = new XYSeries(m.getKey());
            for (var p : m.getValue().entrySet()) {
                if (p.getValue() != null && p.getValue() > 0) s.add(p.getKey().doubleValue(), p.getValue().doubleValue());
            }
            data.addSeries(s);
        }
        JFreeChart chart = ChartFactory.createXYLineChart("Wall time per frame, with and without agents",
                "objects in the scene", "ms per frame", data, PlotOrientation.VERTICAL, true, false, false);
        XYPlot plot = chart.getXYPlot();
        plot.setRenderer(new XYLineAndShapeRenderer(true, true));
        // LogarithmicAxis labels plain numbers (10, 100, 1000) where LogAxis writes 10^1.7.
        LogarithmicAxis x = new LogarithmicAxis("objects in the scene (log)");
        x.setStrictValuesFlag(false);
        x.setAllowNegativesFlag(false);
        plot.setDomainAxis(x);
        LogarithmicAxis y = new LogarithmicAxis("ms per frame after the first (log)");
        y.setStrictValuesFlag(false);
        plot.setRangeAxis(y);
        save(chart, png);
    }

    private static void save(JFreeChart chart, Path png) {
        chart.setBackgroundPaint(Color.WHITE);
        // JFreeChart's grey plot area makes the light series (yellow, green) hard to read.
        chart.getPlot().setBackgroundPaint(Color.WHITE);
        if (chart.getPlot() instanceof XYPlot xy) {
            xy.setDomainGridlinePaint(Color.LIGHT_GRAY);
            xy.setRangeGridlinePaint(Color.LIGHT_GRAY);
            for (int i = 0; i < xy.getDataset().getSeriesCount(); i++) xy.getRenderer().setSeriesPaint(i, PALETTE[i % PALETTE.length]);
        } else if (chart.getPlot() instanceof org.jfree.chart.plot.CategoryPlot cp) {
            cp.setRangeGridlinePaint(Color.LIGHT_GRAY);
            for (int i = 0; i < cp.getDataset().getRowCount(); i++) cp.getRenderer().setSeriesPaint(i, PALETTE[i % PALETTE.length]);
        }
        try {
            ChartUtils.saveChartAsPNG(png.toFile(), chart, WIDTH, HEIGHT);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + png + ": " + e.getMessage(), e);
        }
    }
}
