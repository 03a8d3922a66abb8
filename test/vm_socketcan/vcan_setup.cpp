#include "test/vm_socketcan/vcan_setup.hpp"

#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/mount.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ace::test {

namespace {

struct Request {
  nlmsghdr header;
  ifinfomsg info;
  char attrs[512];
};

rtattr* add_attr(Request& req, unsigned short type, const void* data, std::size_t len) {
  auto* rta =
      reinterpret_cast<rtattr*>(reinterpret_cast<char*>(&req) + NLMSG_ALIGN(req.header.nlmsg_len));
  rta->rta_type = type;
  rta->rta_len = static_cast<unsigned short>(RTA_LENGTH(len));
  if (len > 0) std::memcpy(RTA_DATA(rta), data, len);
  req.header.nlmsg_len = NLMSG_ALIGN(req.header.nlmsg_len) + RTA_ALIGN(rta->rta_len);
  return rta;
}

std::string talk(Request& req) {
  const int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) return std::string("netlink socket: ") + std::strerror(errno);
  sockaddr_nl kernel{};
  kernel.nl_family = AF_NETLINK;
  std::string result;
  if (sendto(fd, &req, req.header.nlmsg_len, 0, reinterpret_cast<sockaddr*>(&kernel),
             sizeof kernel) < 0) {
    result = std::string("netlink send: ") + std::strerror(errno);
  } else {
    char buf[4096];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    const auto* h = reinterpret_cast<const nlmsghdr*>(buf);
    if (n < 0) {
      result = std::string("netlink recv: ") + std::strerror(errno);
    } else if (h->nlmsg_type == NLMSG_ERROR) {
      const auto* e = static_cast<const nlmsgerr*>(NLMSG_DATA(h));
      if (e->error != 0) result = std::string("netlink: ") + std::strerror(-e->error);
    }
  }
  close(fd);
  return result;
}

Request new_request(unsigned short type, unsigned short flags) {
  Request req{};
  req.header.nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
  req.header.nlmsg_type = type;
  req.header.nlmsg_flags = static_cast<unsigned short>(NLM_F_REQUEST | NLM_F_ACK | flags);
  req.info.ifi_family = AF_UNSPEC;
  return req;
}

}  // namespace

std::string add_vcan(const std::string& name) {
  Request req = new_request(RTM_NEWLINK, NLM_F_CREATE | NLM_F_EXCL);
  add_attr(req, IFLA_IFNAME, name.c_str(), name.size() + 1);
  rtattr* linkinfo = add_attr(req, IFLA_LINKINFO, nullptr, 0);
  add_attr(req, IFLA_INFO_KIND, "vcan", 4);
  linkinfo->rta_len = static_cast<unsigned short>(
      reinterpret_cast<char*>(&req) + req.header.nlmsg_len - reinterpret_cast<char*>(linkinfo));
  return talk(req);
}

std::string set_link(const std::string& name, bool up, int mtu) {
  const unsigned index = if_nametoindex(name.c_str());
  if (index == 0) return "no interface " + name;
  Request req = new_request(RTM_NEWLINK, 0);
  req.info.ifi_index = static_cast<int>(index);
  req.info.ifi_change = IFF_UP;
  req.info.ifi_flags = up ? IFF_UP : 0;
  if (mtu > 0) add_attr(req, IFLA_MTU, &mtu, sizeof mtu);
  return talk(req);
}

}  // namespace ace::test

namespace ace::test {

std::string ensure_devpts() {
  if (::access("/dev/pts/ptmx", F_OK) == 0) return {};
  if (::mkdir("/dev/pts", 0755) != 0 && errno != EEXIST) {
    return std::string("mkdir /dev/pts: ") + std::strerror(errno);
  }
  if (::mount("devpts", "/dev/pts", "devpts", 0, "ptmxmode=0666,mode=0620") != 0) {
    return std::string("mount devpts: ") + std::strerror(errno);
  }
  return {};
}

}  // namespace ace::test
