package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.analysis.BehaviourPredictor;
import org.visitortracker.core.analysis.GroundPoint;
import org.visitortracker.core.model.Prediction;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Set;

/**
 * The paper's behaviour-prediction agent: predicts each visitor's next position from its history
 * (see {@link BehaviourPredictor}); predictions are stored in H2 and scored when their frame comes.
 */
public class BehaviourPredictionAgent extends VtAgent {
    private BehaviourPredictor predictor;
    private long predictions;

    @Override
    protected String serviceType() { return Protocol.SVC_PREDICTION; }

    @Override
    protected Set<String> upstreamTypes() { return Set.of(Protocol.SVC_POSITION); }

    @Override
    protected void onStart() {
        predictor = ctx.factory().newPredictor();
        handle(Protocol.POSITIONS, this::onPositions);
    }

    private void onPositions(ACLMessage m) {
        Messages.Positions p = AclCodec.readJson(m, Messages.Positions.class);
        for (GroundPoint g : p.points()) {
            Prediction pr = predictor.observe(g.visitorId(), g.frame(), g.imageX(), g.imageY());
            if (pr != null) {
                predictions++;
                if (ctx.store() != null) ctx.store().addPrediction(pr);
            }
        }
        for (int id : p.departed()) predictor.forget(id);
    }

    @Override
    protected Map<String, Object> statistics() {
        Map<String, Object> s = new LinkedHashMap<>();
        s.put("predictions", predictions);
        s.put("horizon_frames", predictor.horizon());
        s.put("scored", predictor.scoredPredictions());
        s.put("mean_error_px", predictor.meanError());
        return s;
    }
}
