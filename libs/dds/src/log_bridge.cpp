#include "swarm/dds/log_bridge.hpp"

#include <fastdds/dds/log/Log.hpp>

#include "swarm/dds/fastdds_errors.hpp"

namespace swarm::dds {
namespace {

class SpdlogConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  explicit SpdlogConsumer(std::shared_ptr<spdlog::logger> logger) : logger_(std::move(logger)) {}
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    using eprosima::fastdds::dds::Log;
    const char* category = entry.context.category ? entry.context.category : "fastdds";
    switch (entry.kind) {
      case Log::Kind::Error:
        logger_->error("[fastdds {}] {}", category, entry.message);
        break;
      case Log::Kind::Warning:
        // Unmatching a writer that went away is routine at shutdown, not worth a warning.
        // So is data from a writer whose reader this process has just deleted.
        if (entry.message.find("Automatically unmatching") != std::string::npos ||
            entry.message.find("NO readers are listening") != std::string::npos ||
            // Best-effort streams (poses, clock) may skip samples a slow reader did not take:
            // that is what best effort means, not a fault.
            entry.message.find("overtook reader in datasharing pool") != std::string::npos ||
            entry.message.find("is overidden") != std::string::npos ||
            entry.message.find("detected on datasharing writer") != std::string::npos ||
            entry.message.find("was configured to have a large history") != std::string::npos ||
            // DDS Security: samples that arrive while two participants still exchange keys.
            entry.message.find("No key material yet") != std::string::npos) {
          logger_->debug("[fastdds {}] {}", category, entry.message);
        } else {
          logger_->warn("[fastdds {}] {}", category, entry.message);
        }
        break;
      default:
        logger_->debug("[fastdds {}] {}", category, entry.message);
        break;
    }
  }

 private:
  std::shared_ptr<spdlog::logger> logger_;
};

}  // namespace

void forward_fastdds_log(std::shared_ptr<spdlog::logger> logger) {
  using eprosima::fastdds::dds::Log;
  Log::ClearConsumers();
  Log::RegisterConsumer(std::make_unique<SpdlogConsumer>(std::move(logger)));
  // Clearing the consumers removed the one that keeps errors for the profile checks.
  detail::register_error_capture();
  Log::SetVerbosity(Log::Kind::Warning);
}

}  // namespace swarm::dds
