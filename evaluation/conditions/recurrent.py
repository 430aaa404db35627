"""RNN and LSTM (section 4.6.1): customer utterance vectors in, the agent's speech cluster out.

A many-to-one recurrent network over the customer's utterances so far (one
step per customer turn, a silence is a zero vector), 100 recurrent units, a
softmax over the fold's agent speech clusters; trained with cross entropy on
every turn whose agent utterance was clustered.  Where the thesis trained for
a fixed 1,000 epochs with Adagrad (learning rate 0.001), cuecard trains with
Adam (learning rate 0.001) and stops early on a validation split of the
training interactions (10%, patience 10 epochs), keeping the best weights:
on 173 interactions a fixed epoch count either under- or over-fits.  The
input drops n-grams seen in only one training utterance: on a travel-agent
fold that took the LSTM's fit from 137 s to 51 s (one thread).  torch is
imported here only, when the condition is fitted.
"""

from __future__ import annotations

import numpy as np

from cuecard.compiler.progress import advance
from cuecard.runtime.vectorizer import UtteranceVectorizer

from .base import Condition, Responder

HIDDEN = 100
MAX_EPOCHS = 300
PATIENCE = 10
VALIDATION = 0.1
MIN_DF = 2


def _sequences(training):
    """Per training interaction: customer texts and the agent action index that followed (-1: none)."""
    compiled = training.report.state
    agent = compiled.actions["agent"]
    label_of = {(u.interaction, u.turn): int(label) for u, label in zip(compiled.utterances["agent"], agent.labels)}
    out = []
    for i, inter in enumerate(compiled.turns):
        texts, targets = [], []
        for k in range(0, len(inter.turns) - 1, 2):
            texts.append(inter.turns[k].text)
            targets.append(label_of.get((i, k + 1), -1))
        out.append((texts, targets))
    return out, list(agent.ids)


class _Recurrent(Responder):
    def __init__(self, net, vectorizer, ids, information):
        self.net, self.vectorizer, self.ids, self.information = net, vectorizer, ids, information
        self.reset()

    def reset(self):
        self.hidden = None

    def respond(self, text, location, gold_topic):
        import torch

        x = torch.from_numpy(_dense(self.vectorizer, [text]))[None]  # (1, 1, features)
        with torch.no_grad():
            logits, self.hidden = self.net(x, self.hidden)
        return self.information.of(self.ids[int(logits[0, -1].argmax())])


def _dense(vectorizer, texts) -> np.ndarray:
    out = np.zeros((len(texts), vectorizer.n_features), dtype=np.float32)
    for row, text in enumerate(texts):
        if text:
            indices, weights = vectorizer.vector(text)
            out[row, indices] = weights
    return out


class _RecurrentCondition(Condition):
    cell = "RNN"

    def fit(self, training):
        import torch
        from torch import nn

        torch.manual_seed(0)
        sequences, ids = _sequences(training)
        # features seen once in training teach a network nothing and were most of the LSTM's time (min_df)
        vectorizer = UtteranceVectorizer(min_df=MIN_DF).fit([t for texts, _ in sequences for t in texts if t])
        longest = max(len(texts) for texts, _ in sequences)
        x = np.zeros((len(sequences), longest, vectorizer.n_features), dtype=np.float32)
        y = np.full((len(sequences), longest), -1, dtype=np.int64)
        for n, (texts, targets) in enumerate(sequences):
            x[n, : len(texts)] = _dense(vectorizer, texts)
            y[n, : len(targets)] = targets
        x, y = torch.from_numpy(x), torch.from_numpy(y)
        order = np.random.default_rng(0).permutation(len(sequences))
        n_val = max(1, int(round(VALIDATION * len(sequences))))
        val, train = torch.from_numpy(order[:n_val]), torch.from_numpy(order[n_val:])
        net = _network(getattr(nn, self.cell), vectorizer.n_features, len(ids))
        optimiser = torch.optim.Adam(net.parameters(), lr=1e-3)
        loss_fn = nn.CrossEntropyLoss(ignore_index=-1)
        best, best_state, waited = float("inf"), None, 0
        what = f"training the {self.cell} (at most {MAX_EPOCHS} epochs)"
        for epoch in range(MAX_EPOCHS):
            advance(what, epoch, MAX_EPOCHS)
            net.train()
            for batch in train[torch.randperm(len(train))].split(32):
                optimiser.zero_grad()
                logits, _ = net(x[batch])
                loss = loss_fn(logits.reshape(-1, len(ids)), y[batch].reshape(-1))
                loss.backward()
                optimiser.step()
            net.eval()
            with torch.no_grad():
                logits, _ = net(x[val])
                val_loss = float(loss_fn(logits.reshape(-1, len(ids)), y[val].reshape(-1)))
            if val_loss < best - 1e-4:
                best, best_state, waited = val_loss, {k: v.clone() for k, v in net.state_dict().items()}, 0
            else:
                waited += 1
                if waited >= PATIENCE:
                    break
        advance(what, MAX_EPOCHS, MAX_EPOCHS)  # early stopping ends the bar too
        if best_state is not None:
            net.load_state_dict(best_state)
        net.eval()
        return _Recurrent(net, vectorizer, ids, training.information)


def _network(cell, n_in: int, n_out: int):
    """The recurrent layer and a linear read-out (the softmax is in the loss)."""
    from torch import nn

    class Network(nn.Module):
        def __init__(self):
            super().__init__()
            self.recurrent = cell(n_in, HIDDEN, batch_first=True)
            self.out = nn.Linear(HIDDEN, n_out)

        def forward(self, x, hidden=None):
            states, hidden = self.recurrent(x, hidden)
            return self.out(states), hidden

    return Network()


class Rnn(_RecurrentCondition):
    name = "rnn"
    description = "a 100-unit RNN over the customer's utterance vectors, softmax over agent speech clusters"
    cell = "RNN"


class Lstm(_RecurrentCondition):
    name = "lstm"
    description = "the same with an LSTM layer"
    cell = "LSTM"
