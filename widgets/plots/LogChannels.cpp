#include "plots/LogChannels.hpp"

#include <string>
#include <vector>

#include "io/log_channels.hpp"
#include "plots/TimeSeriesView.hpp"

namespace auvmag::widgets {

void offerLogChannels(TimeSeriesView& view, const std::shared_ptr<const io::DiveLog>& log) {
  std::vector<TimeSeriesView::ChannelChoice> choices;
  if (!log) {
    view.setChannelChoices({}, nullptr, nullptr);
    return;
  }
  for (const io::ChannelInfo& c : io::numericChannels(*log)) {
    if (c.name == "time") continue;  // the time axis already
    choices.push_back({QString::fromStdString(c.name), QString::fromStdString(c.unit)});
  }
  const std::weak_ptr<const io::DiveLog> weak = log;
  view.setChannelChoices(std::move(choices),
                         std::shared_ptr<const std::vector<double>>(log, &log->time_s),
                         [weak](const QString& key) -> std::shared_ptr<const std::vector<double>> {
                           const auto held = weak.lock();
                           if (!held) return nullptr;
                           auto values = io::channelValues(*held, key.toStdString());
                           if (values.empty()) return nullptr;
                           return std::make_shared<const std::vector<double>>(std::move(values));
                         });
}

}  // namespace auvmag::widgets
