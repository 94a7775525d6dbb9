package org.visitortracker.agents;

import org.visitortracker.core.analysis.DirectionEstimator;
import org.visitortracker.core.analysis.GroundPoint;

/** The paper's direction agent: each visitor's heading, degrees (NaN while standing still). */
public class DirectionAgent extends KinematicsAgent {
    private DirectionEstimator direction;

    @Override
    protected String serviceType() { return Protocol.SVC_DIRECTION; }

    @Override
    protected void onStart() {
        direction = ctx.factory().newDirectionEstimator();
        super.onStart();
    }

    @Override
    protected String quantity() { return "direction"; }

    @Override
    protected double measure(GroundPoint p) { return direction.update(p); }

    @Override
    protected void forget(int visitorId) { direction.forget(visitorId); }
}
