package org.visitortracker.agents;

import jade.lang.acl.ACLMessage;
import org.visitortracker.core.track.LostVisitor;
import org.visitortracker.core.track.LostVisitorSearch;
import org.visitortracker.core.track.Recovery;

import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The paper's search agent: keeps the visitors that were lost, predicts where each should be now from
 * its last position, direction and history, and looks for it among the objects nobody identified,
 * giving the identity back when it finds one (the core: {@link LostVisitorSearch}).
 */
public class SearchAgent extends VtAgent {
    private LostVisitorSearch search;
    private int searchedFor;
    private int found;

    @Override
    protected String serviceType() { return Protocol.SVC_SEARCH; }

    @Override
    protected Set<String> upstreamTypes() { return Set.of(Protocol.SVC_HISTOGRAM); }

    @Override
    protected void onStart() {
        search = ctx.factory().newSearch();
        handle(Protocol.SEARCH, this::onSearch);
    }

    private void onSearch(ACLMessage m) {
        Messages.SearchRequest q = AclCodec.readJson(m, Messages.SearchRequest.class);
        for (int id : q.forget()) search.forget(id);
        for (LostVisitor v : q.newlyLost()) search.onLost(v);
        searchedFor += q.newlyLost().size();
        List<Recovery> rec = search.search(q.frame(), q.unmatched());
        found += rec.size();
        ACLMessage r = reply(m, ACLMessage.INFORM);
        AclCodec.writeJson(r, new Messages.SearchReply(q.frame(), rec));
        deliver(r);
    }

    @Override
    protected Map<String, Object> statistics() {
        return Map.of("lost", searchedFor, "recovered", found, "still_lost", search.lostIds().size());
    }
}
