#pragma once
/// @file
/// The abstract transfer function that the document, the history tree, sessions and renderers
/// hold. A 1D TF over data values is the SDK's own kind; plugins add theirs (the SOM designer's
/// map kind, a 2D kind) by registering a factory in initialize(). Nothing outside a kind's own
/// code may assume which kind it holds: renderers only see its Classification.

#include "tfd/Classification.h"
#include "tfd/tfcore_export.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>

#include <functional>
#include <memory>

namespace tfd {

class JobControl;
class TransferFunction1D;

/// What a TF may compute before it classifies: the volume (shared, so derived items can be
/// stored for it), the document's derived data and a job's control (progress, cancel).
struct PrepareContext {
    std::shared_ptr<const Volume> volume;
    DerivedData* derived = nullptr;
    const JobControl* control = nullptr;
};

class TFCORE_EXPORT TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::TransferFunction)

public:
    virtual ~TransferFunction();

    /// A stable identifier of the kind, stored as "kind" in JSON ("tf1d", ...).
    virtual QString kind() const = 0;
    virtual std::unique_ptr<TransferFunction> clone() const = 0;
    /// The full state, including "kind"; fromJson(toJson()) gives an equal TF.
    virtual QJsonObject toJson() const = 0;
    virtual bool equals(const TransferFunction& other) const = 0;
    /// What the renderers draw: one of the render contract's classifications, or a refusal
    /// saying why not (the data it reads is not computed yet, say).
    virtual Classification classify(const ClassifyContext& context) const = 0;
    /// Computes the derived data classify() reads (a 2D TF's gradient magnitude), once per
    /// volume: hosts call it on their job runner when the TF is shown, the CLI before it renders.
    /// It may take long and may throw JobCancelled. Default: nothing to compute.
    virtual void prepare(const PrepareContext& context) const;

    /// classify(), with a refusal's reason prefixed by the kind ("Transfer function kind
    /// \"som-map\": ..."), so every message names it.
    Classification classification(const ClassifyContext& context) const;

    /// The TF as a 1D TF, for what holds only those (other tools' files, ParaView, a legend):
    /// by default its classification's 1D table over a field, one point per entry (needs
    /// `context`); null for kinds without one colour per value, or without a context. The 1D kind
    /// returns itself, exactly.
    virtual std::unique_ptr<TransferFunction1D> toOneDimensional(const ClassifyContext* context) const;

    using Factory = std::function<std::unique_ptr<TransferFunction>(const QJsonObject&, QString* error)>;
    /// Kinds register a factory so sessions and the history tree can rebuild any TF. The 1D kind
    /// is registered by the SDK itself; plugins register theirs in initialize().
    static void registerKind(const QString& kind, Factory factory);
    static void unregisterKind(const QString& kind);
    static bool isKindRegistered(const QString& kind);
    static QStringList registeredKinds();
    /// Returns nullptr and sets *error (naming the problem) for unknown kinds or bad content.
    static std::unique_ptr<TransferFunction> fromJson(const QJsonObject& json, QString* error = nullptr);
    /// As fromJson, but a kind no loaded plugin provides becomes an UnknownTransferFunction that
    /// keeps its JSON untouched (sessions and history keep what they cannot show); `note` then
    /// says so. Broken content of a known kind still fails.
    static std::unique_ptr<TransferFunction> fromJsonKeepingUnknown(const QJsonObject& json, QString* error, QString* note);

protected:
    TransferFunction() = default;
    TransferFunction(const TransferFunction&) = default;
    TransferFunction& operator=(const TransferFunction&) = default;
};

/// A TF whose kind no loaded plugin provides: its JSON is kept exactly and written back
/// unchanged; it cannot be drawn (its classification is a refusal naming the kind).
class TFCORE_EXPORT UnknownTransferFunction final : public TransferFunction {
    Q_DECLARE_TR_FUNCTIONS(tfd::UnknownTransferFunction)

public:
    explicit UnknownTransferFunction(QJsonObject json) : m_json(std::move(json)) {}
    QString kind() const override;
    std::unique_ptr<TransferFunction> clone() const override { return std::make_unique<UnknownTransferFunction>(*this); }
    QJsonObject toJson() const override { return m_json; }
    bool equals(const TransferFunction& other) const override;
    Classification classify(const ClassifyContext& context) const override;

private:
    QJsonObject m_json;
};

}  // namespace tfd
